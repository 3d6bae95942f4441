#pragma once
// Turbulence statistics on one x plane of a fluid, for the inflow
// validations: running sums of the velocity at every (y, z), then each
// component's sigma about a given mean flow and its integral length scale.
// For a signal periodic in time (a frozen box carried past the plane over
// exactly one period) the length follows from the sums alone:
//   L = (1/2) Lbox sum_p (mean_t u')^2 / sum_p mean_t(u'^2),
// the correlation integral with Taylor's hypothesis (turbulent_inflow.cpp).
#include "lbm/fluid.hpp"

#include <mpi.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace velarium::lbm::validation {

class PlaneStatistics {
 public:
  // The plane x = `plane` (global cell) of a domain ny x nz cells across.
  PlaneStatistics(long plane, int ny, int nz)
      : plane_(plane), ny_(ny), nz_(nz), sum_(3 * std::size_t(ny) * nz), sumSq_(sum_.size()) {}

  // Adds the plane's present velocity (lattice units; collective).
  template <class L, class Real>
  void sample(const Fluid<L, Real>& fluid, MPI_Comm comm) {
    std::vector<double> local(sum_.size(), 0.0);
    const int n = fluid.shape().n;
    for (std::size_t lb = 0; lb < fluid.blocks().size(); ++lb) {
      const auto& b = fluid.blocks()[lb];
      if (b.coord[0] != plane_ / n) continue;
      const auto m = fluid.macroscopic(int(lb));
      for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y) {
          const std::size_t q = (std::size_t(z) * n + y) * n + std::size_t(plane_ % n);
          const std::size_t p = index(0, b.coord[2] * n + z, b.coord[1] * n + y);
          local[p] = m.ux[q];
          local[index(1, 0, 0) + p] = m.uy[q];
          local[index(2, 0, 0) + p] = m.uz[q];
        }
    }
    MPI_Allreduce(MPI_IN_PLACE, local.data(), int(local.size()), MPI_DOUBLE, MPI_SUM, comm);
    add(local);
  }
  // Adds a sample given as values[component][z][y].
  void add(const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      sum_[i] += values[i];
      sumSq_[i] += values[i] * values[i];
    }
    ++samples_;
  }

  // The mean of component c over rows z0..z1-1 and all samples.
  double mean(int c, int z0, int z1) const {
    double s = 0;
    for (int z = z0; z < z1; ++z)
      for (int y = 0; y < ny_; ++y) s += sum_[index(c, z, y)];
    return s / (double(ny_) * (z1 - z0) * double(samples_));
  }
  // sigma of component c over rows z0..z1-1 about the mean flow meanOf(z),
  // and L over the sampled period as a fraction of the box's length. The
  // mean must be the flow's, not each row's own: a row's time mean holds
  // part of the field's streamwise-constant modes, which carry L.
  template <class Mean>
  std::pair<double, double> sigmaAndLengthFraction(int c, int z0, int z1, Mean&& meanOf) const {
    double var = 0, meanSq = 0;
    for (int z = z0; z < z1; ++z) {
      const double mean = meanOf(z);
      for (int y = 0; y < ny_; ++y) {
        const double m = sum_[index(c, z, y)] / double(samples_);
        var += sumSq_[index(c, z, y)] / double(samples_) - 2 * mean * m + mean * mean;
        meanSq += (m - mean) * (m - mean);
      }
    }
    return {std::sqrt(var / double(ny_ * (z1 - z0))), 0.5 * meanSq / var};
  }
  std::size_t index(int c, long z, long y) const { return (std::size_t(c) * nz_ + std::size_t(z)) * ny_ + std::size_t(y); }

 private:
  long plane_;
  int ny_, nz_;
  long samples_ = 0;
  std::vector<double> sum_, sumSq_;  // [component][z][y]
};

}  // namespace velarium::lbm::validation
