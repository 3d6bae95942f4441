// Constant-strain patch test for both surface elements: a homogeneous
// deformation x = A·X of a distorted patch gives the same strain in every
// element and no internal force at the interior node. And the singular-model
// message names the nodes nothing holds.
#include "membrane/material/plane_stress.hpp"
#include "membrane/solver/statics.hpp"

#include <gtest/gtest.h>

using namespace velarium::membrane;

namespace {

// 3×3 nodes on the unit square, the centre node moved off-centre.
Mesh patch(bool quads) {
  Mesh m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.nodes.emplace_back(0.5 * i, 0.5 * j, 0.0);
  m.nodes[4] = Eigen::Vector3d(0.62, 0.41, 0.0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 3 * j + i, b = a + 1, c = a + 4, d = a + 3;
      if (quads) m.quads.push_back({a, b, c, d});
      else {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
    }
  return m;
}

MembraneSection fabric() {
  MembraneSection s;
  s.C = orthotropicPlaneStress(1e6, 0.6e6, 0.25, 0.1e6);
  s.thickness = 1e-3;
  s.direction = Eigen::Vector3d(1, 1, 0);
  return s;
}

}  // namespace

TEST(PatchTest, ConstantStrainBothElements) {
  for (bool quads : {false, true}) {
    Model model(patch(quads));
    model.setMembraneSection(fabric());
    Assembler assembler(model);
    Eigen::Matrix3d A;
    A << 1.03, 0.01, 0, -0.02, 0.98, 0, 0.04, 0.02, 1;  // stretch, shear and a tilt out of plane
    Eigen::VectorXd u(model.dofCount());
    for (int n = 0; n < model.nodeCount(); ++n)
      u.segment<3>(3 * n) = (A - Eigen::Matrix3d::Identity()) * model.reference()[n];
    Eigen::VectorXd f;
    assembler.internal(u, f, nullptr);
    const double scale = f.cwiseAbs().maxCoeff();
    EXPECT_GT(scale, 0);
    EXPECT_LT(f.segment<3>(3 * 4).norm(), 1e-12 * scale) << (quads ? "quads" : "triangles");
    // Same strain everywhere.
    auto strainOf = [&](const auto& e, auto shape) {
      using Shape = decltype(shape);
      NodeMatrix<Shape> x;
      for (int I = 0; I < Shape::nodes; ++I) x.col(I) = model.reference()[e.nodes[I]] + u.segment<3>(3 * e.nodes[I]);
      return surfaceStrain<Shape>(e.ref.points[0], x).E;
    };
    const Eigen::Vector3d E0 = quads ? strainOf(model.quads()[0], Quad{}) : strainOf(model.triangles()[0], Triangle{});
    for (const auto& e : model.triangles()) EXPECT_LT((strainOf(e, Triangle{}) - E0).norm(), 1e-13);
    for (const auto& e : model.quads()) EXPECT_LT((strainOf(e, Quad{}) - E0).norm(), 1e-13);
  }
}

TEST(Statics, SingularModelNamesTheNodes) {
  Model model(patch(false));
  model.setMembraneSection(fabric());
  Statics statics(model);
  Loads loads;
  loads.nodal.push_back({4, {1, 0, 0}});
  try {
    statics.solve(loads);
    FAIL() << "an unsupported patch must not solve";
  } catch (const SingularStructure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unconstrained nodes"), std::string::npos) << what;
    EXPECT_NE(what.find("4 (z)"), std::string::npos) << what;
  }
}

TEST(Statics, UnknownSetIsNamed) {
  Model model(patch(false));
  try {
    model.fix("edge");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown node set 'edge'"), std::string::npos) << e.what();
  }
}

TEST(Model, BadInputIsNamed) {
  Mesh m = patch(false);
  m.nodes[4] = m.nodes[0];  // triangles 0, 1, 2 and 5 touch node 4: triangle 0 collapses
  Model model(m);
  try {
    model.setMembraneSection(fabric());
    FAIL() << "a zero-area triangle must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 0 has zero area"), std::string::npos) << e.what();
  }
  MembraneSection thin = fabric();
  thin.thickness = 0;
  Model ok(patch(true));
  EXPECT_THROW(ok.setMembraneSection(thin), std::invalid_argument);
}
