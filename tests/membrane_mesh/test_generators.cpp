// Rectangle, strip and four-point sail: counts, areas, sets and orientation.
#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/mesh_error.hpp"
#include "membrane/mesh/rectangle.hpp"
#include "membrane/mesh/sail.hpp"
#include "membrane_mesh/mesh_checks.hpp"

#include <gtest/gtest.h>

namespace velarium::membrane {
namespace {

TEST(Rectangle, CountsAreaAndSets) {
  RectangleOptions o;
  o.lx = 2.0;
  o.ly = 1.5;
  o.nx = 4;
  o.ny = 3;
  for (auto shape : {CellShape::triangles, CellShape::quads}) {
    o.shape = shape;
    const Mesh m = rectangle(o);
    EXPECT_EQ(m.nodes.size(), 20u);
    EXPECT_EQ(m.triangles.size(), shape == CellShape::triangles ? 24u : 0u);
    EXPECT_EQ(m.quads.size(), shape == CellShape::quads ? 12u : 0u);
    EXPECT_NEAR(surfaceArea(m), 3.0, 1e-12);
    EXPECT_EQ(m.nodeSets.at("edge_xmin").size(), 4u);
    EXPECT_EQ(m.nodeSets.at("edge_ymax").size(), 5u);
    EXPECT_EQ(m.nodeSets.at("boundary").size(), 14u);
    EXPECT_EQ(boundaryNodes(m), m.nodeSets.at("boundary"));
    for (int n : m.nodeSets.at("edge_xmax")) EXPECT_DOUBLE_EQ(m.nodes[n].x(), 2.0);
    for (int n : m.nodeSets.at("edge_ymin")) EXPECT_DOUBLE_EQ(m.nodes[n].y(), 0.0);
    EXPECT_TRUE(m.nodes[m.nodeSets.at("corner_xmax_ymax").at(0)].isApprox(Eigen::Vector3d(2, 1.5, 0)));
    for (const auto& n : nodeNormals(m)) EXPECT_NEAR(n.z(), 1.0, 1e-12);
    test::expectWellFormed(m);
  }
}

TEST(Rectangle, EveryDiagonalChoiceIsOrientedUp) {
  for (auto d : {Diagonal::forward, Diagonal::backward, Diagonal::alternating}) {
    RectangleOptions o;
    o.nx = 3;
    o.ny = 2;
    o.diagonal = d;
    const Mesh m = rectangle(o);
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t)
      EXPECT_GT(triangleAreaVector(m, t).z(), 0);
    test::expectWellFormed(m);
  }
}

TEST(Rectangle, RefusesNonPositiveSize) {
  RectangleOptions o;
  o.lx = 0;
  EXPECT_THROW(rectangle(o), MeshError);
  o.lx = 1;
  o.nx = 0;
  EXPECT_THROW(rectangle(o), MeshError);
}

TEST(Strip, OneCellAcross) {
  const Mesh m = strip(10.0, 0.5, 20);
  EXPECT_EQ(m.quads.size(), 20u);
  EXPECT_EQ(m.nodes.size(), 42u);
  EXPECT_NEAR(surfaceArea(m), 5.0, 1e-12);
}

TEST(FourPointSail, CornersEdgesAndCables) {
  SailOptions o;
  o.n12 = 6;
  o.n23 = 4;
  const Mesh m = fourPointSail(o);
  EXPECT_EQ(m.nodes.size(), 35u);
  EXPECT_EQ(m.triangles.size(), 48u);
  EXPECT_EQ(m.lines.size(), 20u);
  EXPECT_EQ(m.lineSets.at("edge_cable").size(), 20u);
  EXPECT_EQ(m.lineSets.at("edge_1").size(), 6u);
  EXPECT_EQ(m.lineSets.at("edge_2").size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const int c = m.nodeSets.at("corner_" + std::to_string(k + 1)).at(0);
    EXPECT_TRUE(m.nodes[c].isApprox(o.corners[k])) << k;
  }
  // Edge k runs from corner k to corner k+1, and its lines are chained.
  const auto& e3 = m.nodeSets.at("edge_3");
  EXPECT_EQ(e3.front(), m.nodeSets.at("corner_3").at(0));
  EXPECT_EQ(e3.back(), m.nodeSets.at("corner_4").at(0));
  const auto& l3 = m.lineSets.at("edge_3");
  for (size_t s = 0; s + 1 < l3.size(); ++s) EXPECT_EQ(m.lines[l3[s]][1], m.lines[l3[s + 1]][0]);
  // The edge lines are exactly the boundary of the surface.
  EXPECT_EQ(boundaryEdges(m).size(), m.lines.size());
  EXPECT_EQ(boundaryNodes(m), m.nodeSets.at("boundary"));
  test::expectWellFormed(m);
}

TEST(FourPointSail, HyparAreaConvergesAndNodesLieOnSurface) {
  // z = x·y over the unit square: area = ∫∫ sqrt(1 + x² + y²) dx dy.
  const double exact = 1.28078926;
  SailOptions o;
  o.corners = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 1, 1),
               Eigen::Vector3d(0, 1, 0)};
  double previous = 1;
  for (int n : {4, 8, 16}) {
    o.n12 = o.n23 = n;
    const Mesh m = fourPointSail(o);
    for (const auto& x : m.nodes) EXPECT_NEAR(x.z(), x.x() * x.y(), 1e-12);
    const double error = std::abs(surfaceArea(m) - exact);
    EXPECT_LT(error, previous / 3.0) << n;  // second order: ratio ≈ 4
    previous = error;
    for (const auto& nn : nodeNormals(m)) EXPECT_GT(nn.z(), 0);
  }
  EXPECT_LT(previous, 1e-3);
}

TEST(FourPointSail, QuadsMatchTheBilinearPatch) {
  SailOptions o;
  o.shape = CellShape::quads;
  o.n12 = o.n23 = 3;
  const Mesh m = fourPointSail(o);
  EXPECT_EQ(m.quads.size(), 9u);
  test::expectWellFormed(m);
}

TEST(FourPointSail, RefusesCoincidentCorners) {
  SailOptions o;
  o.corners[2] = o.corners[0];
  EXPECT_THROW(fourPointSail(o), MeshError);
}

}  // namespace
}  // namespace velarium::membrane
