// Planform polygons meshed by CGAL: area, edge-length bound, quality, sets,
// lifting, and the refusal of bad outlines.
#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/mesh_error.hpp"
#include "membrane/mesh/planform.hpp"
#include "membrane_mesh/mesh_checks.hpp"

#include <gtest/gtest.h>

namespace velarium::membrane {
namespace {

double longestEdge(const Mesh& m) {
  double longest = 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) longest = std::max(longest, (m.nodes[t[k]] - m.nodes[t[(k + 1) % 3]]).norm());
  return longest;
}

TEST(Planform, LShapeAreaEdgesAndSets) {
  PlanformOptions o;
  o.polygon = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  o.edgeLength = 0.15;
  const Mesh m = planform(o);
  EXPECT_NEAR(surfaceArea(m), 3.0, 1e-12);
  EXPECT_LE(longestEdge(m), 0.15 * (1 + 1e-9));
  EXPECT_GT(m.triangles.size(), 200u);
  for (int k = 1; k <= 6; ++k) {
    const auto& edge = m.nodeSets.at("edge_" + std::to_string(k));
    EXPECT_EQ(edge.front(), m.nodeSets.at("corner_" + std::to_string(k)).at(0));
    EXPECT_EQ(edge.back(), m.nodeSets.at("corner_" + std::to_string(k % 6 + 1)).at(0));
    EXPECT_EQ(m.lineSets.at("edge_" + std::to_string(k)).size(), edge.size() - 1);
  }
  EXPECT_EQ(boundaryNodes(m), m.nodeSets.at("boundary"));
  EXPECT_EQ(boundaryEdges(m).size(), m.lines.size());
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) EXPECT_GT(triangleAreaVector(m, t).z(), 0);
  test::expectWellFormed(m);
}

TEST(Planform, ClockwiseOutlineStillGivesUpwardNormals) {
  PlanformOptions o;
  o.polygon = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  o.edgeLength = 0.25;
  const Mesh m = planform(o);
  EXPECT_NEAR(surfaceArea(m), 1.0, 1e-12);
  for (const auto& n : nodeNormals(m)) EXPECT_NEAR(n.z(), 1.0, 1e-12);
}

TEST(Planform, LiftedByHeightFunction) {
  PlanformOptions o;
  o.polygon = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  o.edgeLength = 0.1;
  o.height = [](double x, double y) { return 0.3 * x * y; };
  const Mesh m = planform(o);
  for (const auto& x : m.nodes) EXPECT_DOUBLE_EQ(x.z(), 0.3 * x.x() * x.y());
  for (const auto& n : nodeNormals(m)) EXPECT_GT(n.z(), 0.8);
  test::expectWellFormed(m);
}

TEST(Planform, RefusesBadOutlines) {
  PlanformOptions o;
  o.polygon = {{0, 0}, {2, 2}, {2, 0}, {0, 1}};  // a bow tie
  try {
    planform(o);
    ADD_FAILURE() << "self-intersecting outline accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("cross"), std::string::npos) << e.what();
  }
  o.polygon = {{0, 0}, {1, 0}};
  EXPECT_THROW(planform(o), MeshError);
  o.polygon = {{0, 0}, {1, 0}, {1, 1}};
  o.edgeLength = 0;
  EXPECT_THROW(planform(o), MeshError);
  o.edgeLength = 1e-6;
  EXPECT_THROW(planform(o), MeshError);
}

}  // namespace
}  // namespace velarium::membrane
