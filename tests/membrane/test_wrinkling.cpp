// A sheet in shear: with the tension-field model it carries no compressive
// principal stress (beyond the small regularizing fraction), without it it
// does. Plane problem (z held), so the wrinkles are in the model, not the mesh.
#include "membrane/material/plane_stress.hpp"
#include "membrane/model/stresses.hpp"
#include "membrane/solver/statics.hpp"

#include <gtest/gtest.h>

using namespace velarium::membrane;

namespace {

double minPrincipal(bool wrinkling, int* wrinkled) {
  const int n = 8;
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.nodes.emplace_back(double(i) / n, double(j) / n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.quads.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  for (int i = 0; i <= n; ++i) {
    m.nodeSets["bottom"].push_back(i);
    m.nodeSets["top"].push_back(n * (n + 1) + i);
  }
  for (int k = 0; k < (n + 1) * (n + 1); ++k) m.nodeSets["all"].push_back(k);
  Model model(std::move(m));
  MembraneSection s;
  s.C = isotropicPlaneStress(1e8, 0.3);
  s.thickness = 1e-3;
  s.prestress = {1e4, 1e4, 0};  // taut to start with
  s.wrinkling = wrinkling;
  model.setMembraneSection(s);
  model.fix("bottom");
  model.fix("all", {false, false, true});
  model.fix("top", {false, true, false});
  Loads loads;
  for (int node : model.nodeSet("top")) loads.nodal.push_back({node, {200.0 / (n + 1), 0, 0}});
  Statics statics(model, {.loadSteps = 4});
  statics.solve(loads);
  double lowest = 1e300;
  *wrinkled = 0;
  for (const auto& p : surfaceStresses(model, statics.displacement())) {
    lowest = std::min(lowest, p.principal(1));
    *wrinkled += p.state == WrinkleState::wrinkled;
  }
  return lowest;
}

}  // namespace

TEST(Wrinkling, ShearedSheetCarriesNoCompression) {
  const double tau = 200.0 / 1e-3;  // nominal shear stress, Pa
  int wrinkled = 0;
  const double off = minPrincipal(false, &wrinkled);
  EXPECT_LT(off, -0.3 * tau);
  EXPECT_EQ(wrinkled, 0);
  const double on = minPrincipal(true, &wrinkled);
  // What remains is η = 1e-6 of the trial compression (strains across the
  // wrinkles are large): tens of Pa against 2e5 Pa of shear.
  EXPECT_GT(on, -1e-3 * tau);
  EXPECT_GT(wrinkled, 0);
}
