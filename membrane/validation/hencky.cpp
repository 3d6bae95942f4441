// Hencky's clamped circular membrane under uniform pressure, solved with the
// full nonlinear model (Green–Lagrange strain, follower pressure) at a small
// load, p·a/(E·h) = 1e-4 (w0/a ≈ 3 %), where the Föppl–von Kármán
// assumptions behind Hencky's series hold to O((w0/a)²) ≈ 0.1 %.
#include "membrane/material/plane_stress.hpp"
#include "membrane/solver/statics.hpp"
#include "membrane/validation/structural.hpp"

#include <cmath>
#include <numbers>

namespace velarium::membrane {
namespace {

// Concentric-ring disc: ring k has 6k nodes, neighbouring rings are stitched
// by walking both rings by angle (near-equilateral triangles throughout).
Mesh ringDisc(double radius, int rings) {
  Mesh m;
  m.nodes.emplace_back(0, 0, 0);
  std::vector<int> inner{0};
  std::vector<double> innerAngle{0};
  for (int k = 1; k <= rings; ++k) {
    std::vector<int> outer;
    std::vector<double> outerAngle;
    for (int j = 0; j < 6 * k; ++j) {
      const double phi = 2 * std::numbers::pi * j / (6 * k);
      outer.push_back(static_cast<int>(m.nodes.size()));
      outerAngle.push_back(phi);
      m.nodes.emplace_back(radius * k / rings * std::cos(phi), radius * k / rings * std::sin(phi), 0);
    }
    const size_t ni = inner.size(), no = outer.size();
    size_t i = 0, j = 0;
    while (i < ni || j < no) {
      // Advance on the ring whose next node comes first in angle.
      const double ai = i < ni ? (i + 1 < ni ? innerAngle[i + 1] : 2 * std::numbers::pi) : 1e9;
      const double ao = j < no ? (j + 1 < no ? outerAngle[j + 1] : 2 * std::numbers::pi) : 1e9;
      if (ni > 1 && ai <= ao) {
        m.triangles.push_back({inner[i % ni], outer[j % no], inner[(i + 1) % ni]});
        ++i;
      } else {
        m.triangles.push_back({inner[i % ni], outer[j % no], outer[(j + 1) % no]});
        ++j;
        if (ni == 1 && j == no) i = ni;
      }
    }
    inner = outer;
    innerAngle = outerAngle;
  }
  m.nodeSets["boundary"] = inner;
  m.nodeSets["centre"] = {0};
  return m;
}

double centreDeflection(double nu, int rings, int* iterations) {
  const double a = 1, E = 1e9, h = 1e-3, load = 1e-4, p = load * E * h / a, C = nu > 0 ? 0.6534 : 0.7183;
  Model model(ringDisc(a, rings));
  MembraneSection s;
  s.C = isotropicPlaneStress(E, nu);
  s.thickness = h;
  model.setMembraneSection(s);
  model.fix("boundary");
  Statics statics(model, {.loadSteps = 1, .maxIterations = 40});
  // An unstressed flat disc has no stiffness out of plane; start Newton from
  // a paraboloid of half Hencky's height (the converged answer does not
  // depend on it).
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.dofCount());
  const double guess = 0.5 * C * a * std::cbrt(load);
  for (int n = 0; n < model.nodeCount(); ++n)
    u(3 * n + 2) = guess * (1 - model.reference()[n].squaredNorm() / (a * a));
  for (int n : model.nodeSet("boundary")) u(3 * n + 2) = 0;
  statics.setDisplacement(u);
  Loads loads;
  loads.pressure = p;
  const StaticsReport r = statics.solve(loads);
  if (iterations) *iterations = r.iterations;
  return statics.displacement()(3 * model.nodeSet("centre")[0] + 2) / a;
}

}  // namespace

std::vector<io::CheckResult> henckyMembrane(const io::ValidationOptions& options) {
  const int rings = options.full ? 64 : 32;
  std::vector<io::CheckResult> out;
  for (double nu : {0.3, 0.0}) {
    const double C = nu > 0 ? 0.6534 : 0.7183;
    const double w0 = centreDeflection(nu, rings, nullptr);
    out.push_back(io::relativeCheck("hencky", "w0/a (nu=" + std::string(nu > 0 ? "0.3" : "0") + ", " +
                                                  std::to_string(rings) + " rings)",
                                    w0, C * std::cbrt(1e-4), 0.01));
  }
  return out;
}

}  // namespace velarium::membrane
