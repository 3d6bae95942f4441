// Loads reach the nodes as stated: per-element pressure equals the uniform
// one, the external vector equals nodal forces, self weight sums to the
// weight of membrane and cables; cable output force is the Cauchy force.
#include "membrane/material/plane_stress.hpp"
#include "membrane/model/stresses.hpp"
#include "membrane/solver/assembler.hpp"

#include <gtest/gtest.h>

using namespace velarium::membrane;

namespace {

// Two triangles and one quad side by side on z = 0, a cable along one edge.
Model mixed() {
  Mesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  m.triangles = {{0, 1, 4}, {0, 4, 3}};
  m.quads = {{1, 2, 5, 4}};
  m.lines = {{3, 4}};
  m.lineSets["edge"] = {0};
  Model model(std::move(m));
  MembraneSection s;
  s.C = isotropicPlaneStress(1e6, 0.3);
  s.thickness = 2e-3;
  s.density = 1500;
  model.setMembraneSection(s);
  model.addCables("edge", {1e5, 10.0, 0.5, true});
  return model;
}

Eigen::Vector3d total(const Eigen::VectorXd& f) { return f.reshaped(3, f.size() / 3).rowwise().sum(); }

}  // namespace

TEST(Loads, PressureUniformEqualsPerElement) {
  const Model model = mixed();
  const Assembler assembler(model);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(model.dofCount());
  Loads uniform, perElement;
  uniform.pressure = 100;
  perElement.elementPressure.assign(model.surfaceCount(), 100.0);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(model.dofCount()), b = a;
  assembler.addPressure(uniform, 1, u, a, nullptr);
  assembler.addPressure(perElement, 1, u, b, nullptr);
  EXPECT_LT((a - b).norm(), 1e-12);
  EXPECT_NEAR(total(a).z(), 100 * 2.0, 1e-10);  // p times the area, along +z (counter-clockwise)
}

TEST(Loads, ExternalVectorEqualsNodalForcesAndSelfWeightSums) {
  const Model model = mixed();
  const Assembler assembler(model);
  Loads nodal, external;
  nodal.nodal.push_back({4, {1, 2, 3}});
  external.external = Eigen::VectorXd::Zero(model.dofCount());
  external.external.segment<3>(12) << 1, 2, 3;
  EXPECT_LT((assembler.deadLoads(nodal, 0.5) - assembler.deadLoads(external, 0.5)).norm(), 1e-15);
  Loads weight;
  weight.gravity = {0, 0, -9.81};
  const double mass = 1500 * 2e-3 * 2.0 + 0.5 * 1.0;
  EXPECT_NEAR(total(assembler.deadLoads(weight, 1)).z(), -9.81 * mass, 1e-10);
}

TEST(Loads, CableForceIsCauchy) {
  const Model model = mixed();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.dofCount());
  EXPECT_NEAR(cableForces(model, u)[0], 10.0, 1e-12);  // the prestress in the reference
  u(3 * 4) = 0.01;                                      // stretch by 1 %
  const double E = (1.01 * 1.01 - 1) / 2;
  EXPECT_NEAR(cableForces(model, u)[0], (1e5 * E + 10) * 1.01, 1e-9);
}
