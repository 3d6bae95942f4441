// Prescribed motion: velocities are the time derivative of the positions.
#include "ibm/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace velarium::ibm;

namespace {

Surface triangle() {
  Surface s;
  s.nodes = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  s.triangles = {{0, 1, 2}};
  return s;
}

void expectDerivative(const PrescribedMotion& m, double t) {
  const double h = 1e-5;
  const Surface a = m.at(triangle(), t - h), b = m.at(triangle(), t + h), c = m.at(triangle(), t);
  for (std::size_t i = 0; i < c.nodes.size(); ++i)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR((b.nodes[i][d] - a.nodes[i][d]) / (2 * h), c.velocities[i][d], 1e-7);
}

}  // namespace

TEST(Motion, RigidRotationAndTranslation) {
  PrescribedMotion m;
  m.velocity = {0.01, 0, -0.02};
  m.angularVelocity = {0.001, 0.002, 0.003};
  m.centre = {0.5, 0.5, 0.5};
  expectDerivative(m, 37);
  // A rotation keeps distances.
  const Surface s = m.at(triangle(), 500);
  const auto& p = s.nodes;
  const double d01 = std::hypot(p[0][0] - p[1][0], p[0][1] - p[1][1], p[0][2] - p[1][2]);
  EXPECT_NEAR(d01, std::sqrt(5.0), 1e-12);
}

TEST(Motion, HarmonicAndTable) {
  PrescribedMotion h;
  h.kind = PrescribedMotion::Kind::Harmonic;
  h.amplitude = {1.5, 0, 0.2};
  h.frequency = 0.01;
  h.phase = 0.3;
  expectDerivative(h, 12.3);
  PrescribedMotion t;
  t.kind = PrescribedMotion::Kind::Table;
  t.times = {0, 10, 20};
  t.displacements = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}};
  expectDerivative(t, 4);
  expectDerivative(t, 15);
  EXPECT_NEAR(t.at(triangle(), 30).nodes[0][1], 2, 1e-15);
}
