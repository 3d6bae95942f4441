// Decaying Taylor-Green vortex, 2D in a periodic N x N x 8 slab:
//   ux =  U sin(kx) cos(ky),  uy = -U cos(kx) sin(ky),
//   rho = 1 - 3 U^2/4 (cos 2kx + cos 2ky),   k = 2 pi / N,
// an exact Navier-Stokes solution whose amplitude decays as exp(-2 nu k^2 t).
// The amplitude is the projection of u onto the initial mode; the decay rate
// is a least-squares fit of its logarithm over one e-folding time. Diffusive
// scaling: nu fixed, U ~ 1/N (Mach ~ dx), steps ~ N^2, so the rate error (from
// lattice dispersion ~ k^2 and compressibility ~ Ma^2) falls as 1/N^2.
#include "lbm/lattice.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <cmath>
#include <string>

namespace velarium::lbm::validation {

namespace {

struct DecayResult {
  double rate = 0;     // fitted, per step
  double exact = 0;    // 2 nu k^2
  double relError() const { return std::abs(rate - exact) / exact; }
};

template <class L, class Real>
DecayResult decay(int N, double U, const CollisionParams& cp, MPI_Comm comm) {
  constexpr int kBlock = 8;
  const DomainSpec spec{{N / kBlock, N / kBlock, 1}, kBlock, {true, true, true}};
  const Domain domain(spec, comm);
  Geometry geometry;
  geometry.cellType = [](const std::array<long, 3>&) { return CellType::Fluid; };
  Fluid<L, Real> fluid(domain, cp, geometry);
  const double k = 2 * M_PI / N;
  fluid.initialize([&](const std::array<long, 3>& c, double& rho, std::array<double, 3>& u) {
    const double x = double(c[0]), y = double(c[1]);
    u = {U * std::sin(k * x) * std::cos(k * y), -U * std::cos(k * x) * std::sin(k * y), 0};
    rho = 1 - 3 * U * U / 4 * (std::cos(2 * k * x) + std::cos(2 * k * y));
  });

  auto amplitude = [&] {
    const auto g = gather(fluid);
    double num = 0, den = 0;
    for (long z = 0; z < g.cells[2]; ++z)
      for (long y = 0; y < N; ++y)
        for (long x = 0; x < N; ++x) {
          const double sx = std::sin(k * x), cx = std::cos(k * x), sy = std::sin(k * y), cy = std::cos(k * y);
          const auto i = g.index(x, y, z);
          num += g.ux[i] * sx * cy - g.uy[i] * cx * sy;
          den += sx * sx * cy * cy + cx * cx * sy * sy;
        }
    return num / den;
  };

  const double nu = (cp.tau - 0.5) / 3;
  DecayResult r;
  r.exact = 2 * nu * k * k;
  // Samples every ~1/64 of the e-folding time over one e-folding time,
  // after a quarter of one: the start is in equilibrium, without the
  // non-equilibrium part of the shear, and sheds a short transient.
  const long eFold = long(1.0 / r.exact);
  const long every = std::max(2L, (eFold / 64) / 2 * 2);
  const long start = eFold / 4;
  while (fluid.time() < start) fluid.step();
  double st = 0, sa = 0, stt = 0, sta = 0;
  int samples = 0;
  for (long t = 0; t <= eFold; t += every) {
    if (t > 0)
      for (long s = 0; s < every; ++s) fluid.step();
    const double a = std::log(amplitude());
    const double tt = double(fluid.time());
    st += tt;
    sa += a;
    stt += tt * tt;
    sta += tt * a;
    ++samples;
  }
  const double slope = (samples * sta - st * sa) / (samples * stt - st * st);
  r.rate = -slope;
  return r;
}

}  // namespace

std::vector<io::CheckResult> taylorGreen(const io::ValidationOptions& options) {
  const std::string name = "taylor-green";
  std::vector<io::CheckResult> out;
  const std::vector<int> sizes = options.full ? std::vector<int>{32, 64, 128} : std::vector<int>{16, 32, 64};
  CollisionParams cp;
  cp.model = CollisionModel::TRT;
  cp.tau = 0.6;
  const double U16 = 0.04;  // amplitude at N = 16 (Mach 0.07), scaled as 1/N
  std::vector<double> errors;
  for (int N : sizes) {
    const auto r = decay<D3Q19, double>(N, U16 * 16.0 / N, cp, options.comm);
    errors.push_back(r.relError());
    auto c = io::relativeCheck(name, "D3Q19 TRT tau=0.6 decay rate N=" + std::to_string(N) + " (rel.)", r.rate,
                               r.exact, 0.01);
    out.push_back(c);
  }
  for (std::size_t i = 1; i < sizes.size(); ++i)
    out.push_back(orderCheck(name,
                             "D3Q19 TRT decay-rate error order N=" + std::to_string(sizes[i - 1]) + "->" +
                                 std::to_string(sizes[i]),
                             observedOrder(errors[i - 1], sizes[i - 1], errors[i], sizes[i]), 2.0, 0.2));
  return out;
}

}  // namespace velarium::lbm::validation
