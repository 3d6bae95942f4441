#include "ibm/forcing.hpp"

#include "ibm/reduction.hpp"
#include "lbm/kernel/stream_collide.hpp"
#include "lbm/lattice.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace velarium::ibm {

template <class L, class Real>
void cellMoments(lbm::Fluid<L, Real>& fluid, const std::vector<Support::Cell>& cells, std::vector<double>& rho,
                 std::vector<std::array<double, 3>>* u) {
  const auto& shape = fluid.shape();
  const bool oddNext = !fluid.natural();  // as Fluid::macroscopic reads them
  rho.resize(cells.size());
  if (u) u->resize(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    auto& b = fluid.blocks()[cells[c].localBlock];
    const auto idx = cells[c].index;
    lbm::BoundaryView<Real> bv(b, shape.cells);
    Real f[L::Q];
    if (oddNext) lbm::loadCell<L, Real, true>(b, shape, idx, f, bv);
    else lbm::loadCell<L, Real, false>(b, shape, idx, f, bv);
    double r = 1, jx = 0, jy = 0, jz = 0;
    for (int i = 0; i < L::Q; ++i) {
      r += f[i];
      jx += L::c[i][0] * double(f[i]);
      jy += L::c[i][1] * double(f[i]);
      jz += L::c[i][2] * double(f[i]);
    }
    rho[c] = r;
    if (!u) continue;
    if (!b.force.empty()) {
      jx += 0.5 * double(b.force[idx]);
      jy += 0.5 * double(b.force[shape.cells + idx]);
      jz += 0.5 * double(b.force[2 * shape.cells + idx]);
    }
    (*u)[c] = {jx / r, jy / r, jz / r};
  }
}

template <class L, class Real>
Forcing<L, Real>::Forcing(const lbm::Domain& domain, ForcingParams params)
    : params_(params), builder_(domain, Kernel(params.kernel)) {
  if (params.iterations < 1)
    throw std::invalid_argument("immersed boundary: forcing iterations must be >= 1, got " +
                                std::to_string(params.iterations));
}

template <class L, class Real>
ForcingReport Forcing<L, Real>::apply(lbm::Fluid<L, Real>& fluid, Markers& markers) {
  const auto& domain = fluid.domain();
  const MPI_Comm comm = domain.comm();
  const int rank = domain.rank();
  const Support& s = builder_.build(markers.position, cellTypes(fluid));
  const int np = s.points();
  const int S = s.slots;

  auto& rho = rho_;
  auto& u = u_;
  cellMoments(fluid, s.cells, rho, &u);
  auto& f = f_;
  f.assign(s.cells.size(), {0, 0, 0});

  // First pass also gives each marker its fluid weight W and density.
  auto& first = result_;
  reduceSupports(s, 5, comm, rank, buf_, first, [&](int c, double w, double* out) {
    out[0] = w;
    out[1] = w * rho[c];
    out[2] = w * u[c][0];
    out[3] = w * u[c][1];
    out[4] = w * u[c][2];
  });
  std::vector<double> W(np), rhoM(np);
  std::vector<std::array<double, 3>> uM(np);
  for (int p = 0; p < np; ++p) {
    const double* r = &first[std::size_t(p) * 5];
    if (!(r[0] > 0))
      throw std::runtime_error("immersed boundary: marker " + std::to_string(p) + " at (" +
                               std::to_string(markers.position[p][0]) + ", " + std::to_string(markers.position[p][1]) +
                               ", " + std::to_string(markers.position[p][2]) + ") has no fluid cell in its support at step " +
                               std::to_string(fluid.time()));
    W[p] = r[0];
    rhoM[p] = r[1] / r[0];
    uM[p] = {r[2] / r[0], r[3] / r[0], r[4] / r[0]};
  }

  ForcingReport rep;
  auto slip = [&](int p) {
    double s2 = 0;
    for (int d = 0; d < 3; ++d) s2 += (markers.velocity[p][d] - uM[p][d]) * (markers.velocity[p][d] - uM[p][d]);
    return std::sqrt(s2);
  };
  auto interpolate = [&] {
    auto& r = result_;
    reduceSupports(s, 3, comm, rank, buf_, r, [&](int c, double w, double* out) {
      out[0] = w * u[c][0];
      out[1] = w * u[c][1];
      out[2] = w * u[c][2];
    });
    for (int p = 0; p < np; ++p)
      for (int d = 0; d < 3; ++d) uM[p][d] = r[std::size_t(p) * 3 + d] / W[p];
  };
  for (int p = 0; p < np; ++p) rep.slipBefore = std::max(rep.slipBefore, slip(p));

  for (auto& F : markers.force) F = {0, 0, 0};
  for (int it = 0; it < params_.iterations; ++it) {
    if (it > 0) interpolate();
    for (int p = 0; p < np; ++p) {
      std::array<double, 3> dF;
      for (int d = 0; d < 3; ++d) {
        dF[d] = 2 * rhoM[p] * (markers.velocity[p][d] - uM[p][d]);
        markers.force[p][d] += dF[d];
      }
      // Spread in marker order: every rank adds to a cell in the same order.
      const double scale = markers.area[p] / W[p];
      for (int k = 0; k < S; ++k) {
        const int c = s.cell[std::size_t(p) * S + k];
        if (c < 0) continue;
        const double w = s.weight[std::size_t(p) * S + k] * scale;
        for (int d = 0; d < 3; ++d) {
          const double df = dF[d] * w;
          f[c][d] += df;
          u[c][d] += df / (2 * rho[c]);
        }
      }
    }
  }
  interpolate();
  double sum2 = 0;
  for (int p = 0; p < np; ++p) {
    const double v = slip(p);
    rep.slipMax = std::max(rep.slipMax, v);
    sum2 += v * v;
    for (int d = 0; d < 3; ++d) rep.lagrangianForce[d] += markers.force[p][d] * markers.area[p];
  }
  rep.slipRms = np > 0 ? std::sqrt(sum2 / np) : 0;

  const std::size_t cells = fluid.shape().cells;
  std::array<double, 3> local{0, 0, 0};
  for (std::size_t c = 0; c < s.cells.size(); ++c) {
    Real* F = fluid.force(s.cells[c].localBlock);
    for (int d = 0; d < 3; ++d) {
      F[d * cells + s.cells[c].index] += Real(f[c][d]);
      local[d] += f[c][d];
    }
  }
  MPI_Allreduce(local.data(), rep.eulerianForce.data(), 3, MPI_DOUBLE, MPI_SUM, comm);
  return rep;
}

#define VELARIUM_IBM_INSTANTIATE(L, R)                                                                    \
  template class Forcing<lbm::L, R>;                                                                    \
  template void cellMoments<lbm::L, R>(lbm::Fluid<lbm::L, R>&, const std::vector<Support::Cell>&,        \
                                       std::vector<double>&, std::vector<std::array<double, 3>>*);
VELARIUM_IBM_INSTANTIATE(D3Q19, double)
VELARIUM_IBM_INSTANTIATE(D3Q19, float)
VELARIUM_IBM_INSTANTIATE(D3Q27, double)
VELARIUM_IBM_INSTANTIATE(D3Q27, float)
#undef VELARIUM_IBM_INSTANTIATE

}  // namespace velarium::ibm
