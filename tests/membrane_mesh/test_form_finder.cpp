// URS form finding on small problems with known answers, and its messages.
#include "membrane/formfinding/form_finder.hpp"
#include "membrane/mesh/annulus.hpp"
#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/rectangle.hpp"
#include "membrane/mesh/sail.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace velarium::membrane {
namespace {

TEST(FormFinder, FlatMembraneIsAlreadyInEquilibrium) {
  RectangleOptions r;
  r.nx = r.ny = 6;
  FormFindingOptions o;
  o.fixed = {"boundary"};
  const FormFindingResult res = findForm(rectangle(r), o);
  EXPECT_TRUE(res.converged);
  EXPECT_LE(res.iterations, 2);
  EXPECT_LT(res.residual, 1e-12);
  for (const auto& x : res.mesh.nodes) EXPECT_NEAR(x.z(), 0.0, 1e-12);
}

TEST(FormFinder, LiftedCornerOfAnAnisotropicSailConvergesToEquilibrium) {
  // A hypar with warp stress twice the fill stress. A constant anisotropic
  // stress is not in in-plane balance on this surface, so a free mesh would
  // drift within it forever: with mesh control (normal-only movement) the
  // shape converges, and every λ reaches the same one.
  SailOptions s;
  s.corners = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0.4), Eigen::Vector3d(1, 1, 0),
               Eigen::Vector3d(0, 1, 0.4)};
  s.n12 = s.n23 = 8;
  FormFindingOptions o;
  o.stress = {2.0, 1.0, 0.0, Eigen::Vector3d(1, 1, 0)};
  o.fixed = {"boundary"};
  o.normalOnly = true;
  const FormFindingResult a = findForm(fourPointSail(s), o);
  EXPECT_TRUE(a.converged);
  EXPECT_LT(a.residual, 1e-5);
  o.lambda = 0.5;
  const FormFindingResult b = findForm(fourPointSail(s), o);
  EXPECT_TRUE(b.converged);
  const int centre = 4 * 9 + 4;
  EXPECT_NEAR(a.mesh.nodes[centre].z(), b.mesh.nodes[centre].z(), 1e-5);
  EXPECT_NEAR(a.mesh.nodes[centre].z(), 0.2, 0.05);  // near the mid-height of the corners
  ASSERT_EQ(a.triangleStress.size(), a.mesh.triangles.size());
  EXPECT_DOUBLE_EQ(a.triangleStress[0].n11, 2.0);
}

TEST(FormFinder, EdgeCablesPullInToArcs) {
  // Flat square, corners fixed, edge cables with force S and isotropic
  // stress n: each free edge becomes an arc of radius S / n (as the issue's
  // four-point sail check states it, here on a plane).
  SailOptions s;
  s.corners = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 0),
               Eigen::Vector3d(0, 1, 0)};
  s.n12 = s.n23 = 16;
  FormFindingOptions o;
  o.stress = SurfaceStress::isotropic(1.0);
  o.cableForce = {{"edge_cable", 2.0}};
  o.fixed = {"corner_1", "corner_2", "corner_3", "corner_4"};
  o.regularization = 0.1;
  const FormFindingResult r = findForm(fourPointSail(s), o);
  ASSERT_TRUE(r.converged);
  // Sagitta of an arc of radius 2 over a chord of 1.
  const double sag = 2.0 - std::sqrt(4.0 - 0.25);
  const auto& edge = r.mesh.nodeSets.at("edge_1");
  const Eigen::Vector3d mid = r.mesh.nodes[edge[edge.size() / 2]];
  EXPECT_NEAR(mid.y(), sag, 0.02 * sag);
}

TEST(FormFinder, NamesUnknownSetsAndBadParameters) {
  const Mesh m = rectangle({});
  FormFindingOptions o;
  o.fixed = {"edge_xmn"};
  try {
    findForm(m, o);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'edge_xmn'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'edge_xmin'"), std::string::npos);  // the valid ones are listed
  }
  o.fixed = {"boundary"};
  o.cableForce = {{"cables", 1.0}};
  EXPECT_THROW(findForm(m, o), std::invalid_argument);
  o.cableForce.clear();
  o.lambda = 1.0;
  EXPECT_THROW(findForm(m, o), std::invalid_argument);
}

TEST(FormFinder, NamesAFreeNodeWithoutStiffness) {
  Mesh m = rectangle({});
  m.nodes.emplace_back(5, 5, 5);  // on no element
  FormFindingOptions o;
  o.fixed = {"boundary"};
  try {
    findForm(m, o);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("node 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace velarium::membrane
