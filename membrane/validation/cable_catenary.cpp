// A cable of unstretched length L0 hanging under its own weight between two
// supports at the same level, span l, against the elastic catenary (Irvine,
// Cable Structures, 1981): l = H·L0/EA + (2H/w)·asinh(w·L0/(2H)) fixes the
// horizontal force H; the mid-span sag is
// d = (H/w)·(sqrt(1 + (w·L0/(2H))²) − 1) + w·L0²/(8·EA).
// (Irvine's cable is Hookean; this one is St. Venant–Kirchhoff, which differs
// by O(strain) ≈ 1e-4 in the elastic stretch only.)
#include "membrane/solver/statics.hpp"
#include "membrane/validation/structural.hpp"

#include <cmath>

namespace velarium::membrane {
namespace {

struct Catenary {
  double H, sag;
};

Catenary irvine(double span, double L0, double w, double EA) {
  auto spanOf = [&](double H) { return H * L0 / EA + 2 * H / w * std::asinh(w * L0 / (2 * H)); };
  double lo = 1e-6 * w * L0, hi = 1e6 * w * L0;  // span grows with H
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (spanOf(mid) < span ? lo : hi) = mid;
  }
  const double H = std::sqrt(lo * hi), q = w * L0 / (2 * H);
  return {H, H / w * (std::sqrt(1 + q * q) - 1) + w * L0 * L0 / (8 * EA)};
}

// n equal chords on a circular arc through (0,0,0) and (span,0,0), sagging
// to −z, whose chords add up to L0: the unstressed reference.
Mesh arcCable(double span, double L0, int n) {
  auto chordSum = [&](double phi) {  // phi: opening angle of the arc
    const double R = span / (2 * std::sin(phi / 2));
    return 2 * n * R * std::sin(phi / (2 * n));
  };
  double lo = 1e-6, hi = 6.0;  // chord sum grows with the opening angle
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chordSum(mid) < L0 ? lo : hi) = mid;
  }
  const double phi = 0.5 * (lo + hi), R = span / (2 * std::sin(phi / 2));
  const double zc = R * std::cos(phi / 2);  // centre above the chord
  Mesh m;
  for (int i = 0; i <= n; ++i) {
    const double a = -phi / 2 + phi * i / n;
    m.nodes.emplace_back(span / 2 + R * std::sin(a), 0, zc - R * std::cos(a));
  }
  for (int i = 0; i < n; ++i) {
    m.lineSets["cable"].push_back(i);
    m.lines.push_back({i, i + 1});
  }
  m.nodeSets["supports"] = {0, n};
  std::vector<int> all(n + 1);
  for (int i = 0; i <= n; ++i) all[i] = i;
  m.nodeSets["all"] = all;
  return m;
}

}  // namespace

std::vector<io::CheckResult> cableCatenary(const io::ValidationOptions& options) {
  const double span = 10, L0 = 10.5, mu = 1, g = 9.81, EA = 1e6;
  const int n = options.full ? 160 : 40;
  Model model(arcCable(span, L0, n));
  model.addCables("cable", {EA, 0, mu, true});
  model.fix("supports");
  model.fix("all", {false, true, false});  // a plane problem
  // Start deeper than the reference so every element is in tension (an
  // unstressed chain is a mechanism).
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.dofCount());
  for (int i = 0; i <= n; ++i) u(3 * i + 2) = 0.01 * model.reference()[i].z();
  Statics statics(model);
  statics.setDisplacement(u);
  Loads loads;
  loads.gravity = {0, 0, -g};
  statics.solve(loads);

  const Catenary ref = irvine(span, L0, mu * g, EA);
  const double sag = -(model.reference()[n / 2].z() + statics.displacement()(3 * (n / 2) + 2));
  const double H = std::abs(statics.internalForce()(0));  // support reaction along the span
  const std::string mesh = " (" + std::to_string(n) + " elements)";
  return {io::relativeCheck("catenary", "mid-span sag" + mesh, sag, ref.sag, 2e-3),
          io::relativeCheck("catenary", "horizontal force H" + mesh, H, ref.H, 2e-3)};
}

}  // namespace velarium::membrane
