// Generalized-α API as the coupling uses it: a step repeated from a saved
// state gives the same result bit for bit; the forces reach the structure;
// Rayleigh damping and ρ∞ < 1 dissipate; lumped and consistent mass are sane.
#include "membrane/material/plane_stress.hpp"
#include "membrane/solver/generalized_alpha.hpp"

#include <gtest/gtest.h>

using namespace velarium::membrane;

namespace {

// A pretensioned square of 2·n² triangles, edges clamped.
Model prestressedSquare(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.nodes.emplace_back(double(i) / n, double(j) / n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      if (i == 0 || j == 0 || i == n || j == n) m.nodeSets["edge"].push_back(j * (n + 1) + i);
  Model model(std::move(m));
  MembraneSection s;
  s.C = isotropicPlaneStress(1e8, 0.3);
  s.thickness = 1e-3;
  s.density = 1000;
  s.prestress = {1e6, 1e6, 0};
  model.setMembraneSection(s);
  model.fix("edge");
  return model;
}

Eigen::VectorXd pushUp(const Model& model, double f) {
  Eigen::VectorXd F = Eigen::VectorXd::Zero(model.dofCount());
  for (int n = 0; n < model.nodeCount(); ++n) F(3 * n + 2) = f;
  return F;
}

}  // namespace

TEST(GeneralizedAlpha, RepeatFromSavedStateIsIdentical) {
  const Model model = prestressedSquare(6);
  GeneralizedAlpha ga(model, {}, {.rhoInfinity = 0.8});
  for (int s = 0; s < 3; ++s) ga.advance(1e-3, pushUp(model, 1.0));
  const State saved = ga.save();
  ga.advance(1e-3, pushUp(model, 2.0));  // a first coupling iterate
  ga.restore(saved);
  ga.advance(1e-3, pushUp(model, 3.0));  // the second from the same start
  const Eigen::VectorXd d1 = ga.displacement(), v1 = ga.velocity(), a1 = ga.acceleration();
  ga.restore(saved);
  ga.advance(1e-3, pushUp(model, 3.0));
  EXPECT_EQ((ga.displacement() - d1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((ga.velocity() - v1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((ga.acceleration() - a1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(ga.time(), 4e-3);
  const int centre = 3 * (3 * 7 + 3) + 2;
  EXPECT_GT(ga.displacement()(centre), 0);
  EXPECT_GT(ga.velocity()(centre), 0);
}

TEST(GeneralizedAlpha, DissipationFromDampingAndRhoInfinity) {
  const Model model = prestressedSquare(4);
  const int centre = 3 * (2 * 5 + 2) + 2;
  auto amplitudeAfter = [&](DynamicsOptions o) {
    GeneralizedAlpha ga(model, {}, o);
    Eigen::VectorXd d0 = Eigen::VectorXd::Zero(model.dofCount());
    d0(centre) = 1e-4;
    ga.initialize(d0);
    double late = 0;
    for (int s = 0; s < 400; ++s) {
      ga.advance(2e-4, {});
      if (s >= 300) late = std::max(late, std::abs(ga.displacement()(centre)));
    }
    return late;
  };
  const double undamped = amplitudeAfter({.rhoInfinity = 1.0});
  EXPECT_GT(undamped, 0.5e-4);
  EXPECT_LT(amplitudeAfter({.rhoInfinity = 1.0, .rayleighMass = 50.0}), 0.8 * undamped);
  EXPECT_LT(amplitudeAfter({.rhoInfinity = 0.0}), undamped);
}

TEST(GeneralizedAlpha, LumpedAndConsistentMassAreBounded) {
  const Model model = prestressedSquare(4);
  double total[2];
  for (bool lumped : {false, true}) {
    GeneralizedAlpha ga(model, {}, {.lumpedMass = lumped});
    // Unit acceleration along x on every free DOF: 1ᵀM1 is the mass it moves.
    Eigen::VectorXd ones(ga.massMatrix().rows());
    const auto& dofs = ga.assembler().dofOfEquation();
    for (int i = 0; i < ones.size(); ++i) ones(i) = dofs[i] % 3 == 0;
    total[lumped] = ones.dot(ga.massMatrix() * ones);
  }
  EXPECT_GT(total[0], 0);
  EXPECT_LT(total[0], 1000 * 1e-3 * 1.0);  // less than the sheet: its edges are held
  // Lumping moves the coupling to the held edge nodes onto the free diagonal.
  EXPECT_GT(total[1], total[0]);
  EXPECT_LT(total[1], 1000 * 1e-3 * 1.0);
}

TEST(GeneralizedAlpha, RejectsRhoInfinityOutsideUnitInterval) {
  const Model model = prestressedSquare(2);
  EXPECT_THROW(GeneralizedAlpha(model, {}, {.rhoInfinity = 1.5}), std::invalid_argument);
}
