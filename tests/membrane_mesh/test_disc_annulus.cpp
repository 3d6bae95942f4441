// Disc and annulus: counts, area convergence, element quality, ring sets.
#include "membrane/mesh/annulus.hpp"
#include "membrane/mesh/disc.hpp"
#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/mesh_error.hpp"
#include "membrane_mesh/mesh_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace velarium::membrane {
namespace {

// Smallest interior angle of all triangles, in degrees.
double minAngle(const Mesh& m) {
  double worst = 180;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = m.nodes[t[(k + 1) % 3]] - m.nodes[t[k]];
      const Eigen::Vector3d b = m.nodes[t[(k + 2) % 3]] - m.nodes[t[k]];
      worst = std::min(worst, std::acos(a.normalized().dot(b.normalized())) * 180 / std::numbers::pi);
    }
  }
  return worst;
}

TEST(Disc, CountsAndBoundary) {
  const Mesh m = disc({2.0, 5, Eigen::Vector3d(1, 2, 3)});
  EXPECT_EQ(m.nodes.size(), 1u + 3 * 5 * 6);  // 1 + Σ 6k
  EXPECT_EQ(m.triangles.size(), 6u * 25);     // 6 n²
  EXPECT_EQ(m.nodeSets.at("boundary").size(), 30u);
  EXPECT_EQ(m.lineSets.at("boundary").size(), 30u);
  for (int n : m.nodeSets.at("boundary"))
    EXPECT_NEAR((m.nodes[n] - Eigen::Vector3d(1, 2, 3)).norm(), 2.0, 1e-12);
  std::vector<int> sorted = m.nodeSets.at("boundary");
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(boundaryNodes(m), sorted);
  for (const auto& n : nodeNormals(m)) EXPECT_NEAR(n.z(), 1.0, 1e-12);
  test::expectWellFormed(m);
}

TEST(Disc, AreaConvergesToPiRSquaredAtSecondOrder) {
  const double exact = std::numbers::pi * 1.5 * 1.5;
  double previous = 0;
  for (int rings : {4, 8, 16, 32}) {
    const Mesh m = disc({1.5, rings});
    const int n = 6 * rings;
    // Exactly the inscribed polygon.
    EXPECT_NEAR(surfaceArea(m), 0.5 * n * 1.5 * 1.5 * std::sin(2 * std::numbers::pi / n), 1e-12);
    const double error = exact - surfaceArea(m);
    EXPECT_GT(error, 0);
    if (previous > 0) {
      EXPECT_NEAR(previous / error, 4.0, 0.05) << rings;
    }
    previous = error;
  }
  EXPECT_LT(previous / exact, 2e-4);
}

TEST(Disc, TrianglesAreWellShaped) {
  // The Hencky test needs elements of uniform quality at every resolution.
  for (int rings : {2, 6, 20}) EXPECT_GT(minAngle(disc({1.0, rings})), 40.0) << rings;
}

TEST(Disc, RefusesBadArguments) {
  EXPECT_THROW(disc({0.0, 4}), MeshError);
  EXPECT_THROW(disc({1.0, 0}), MeshError);
}

TEST(Annulus, CylinderBetweenRings) {
  AnnulusOptions o;
  o.bottom = {1.0, -0.5};
  o.top = {1.0, 0.5};
  o.around = 24;
  o.along = 6;
  const Mesh m = annulus(o);
  EXPECT_EQ(m.nodes.size(), 24u * 7);
  EXPECT_EQ(m.triangles.size(), 2u * 24 * 6);
  EXPECT_EQ(m.nodeSets.at("ring_top").size(), 24u);
  EXPECT_EQ(m.lineSets.at("ring_bottom").size(), 24u);
  for (int n : m.nodeSets.at("ring_top")) EXPECT_DOUBLE_EQ(m.nodes[n].z(), 0.5);
  for (int n : m.nodeSets.at("ring_bottom")) EXPECT_DOUBLE_EQ(m.nodes[n].z(), -0.5);
  EXPECT_EQ(boundaryEdges(m).size(), 48u);
  EXPECT_EQ(boundaryNodes(m), m.nodeSets.at("boundary"));
  // Outward normals.
  const auto normals = nodeNormals(m);
  for (size_t k = 0; k < m.nodes.size(); ++k) {
    const Eigen::Vector3d radial(m.nodes[k].x(), m.nodes[k].y(), 0);
    EXPECT_GT(normals[k].dot(radial.normalized()), 0.99);
  }
  // Staggered rows give near-equilateral triangles when the aspect fits.
  EXPECT_GT(minAngle(m), 45.0);
  test::expectWellFormed(m);
}

TEST(Annulus, AreaConvergesToTheCylinder) {
  const double exact = 2 * std::numbers::pi * 1.0 * 1.0;
  for (auto shape : {CellShape::triangles, CellShape::quads}) {
    AnnulusOptions o;
    o.shape = shape;
    o.around = 64;
    o.along = 4;
    const Mesh m = annulus(o);
    EXPECT_NEAR(surfaceArea(m) / exact, 1.0, 2e-3);
    test::expectWellFormed(m);
  }
}

TEST(Annulus, FlatRingAndCone) {
  AnnulusOptions o;
  o.bottom = {0.5, 0.0};
  o.top = {1.0, 0.0};
  o.around = 128;
  o.along = 8;
  const Mesh flat = annulus(o);
  EXPECT_NEAR(surfaceArea(flat) / (std::numbers::pi * 0.75), 1.0, 1e-3);
  test::expectWellFormed(flat);
  o.top = {0.5, 1.0};
  o.bottom = {1.0, 0.0};
  const Mesh cone = annulus(o);  // slant height sqrt(1.25), mean radius 0.75
  EXPECT_NEAR(surfaceArea(cone) / (2 * std::numbers::pi * 0.75 * std::sqrt(1.25)), 1.0, 1e-3);
}

TEST(Annulus, RefusesCoincidentRings) {
  AnnulusOptions o;
  o.top = o.bottom;
  EXPECT_THROW(annulus(o), MeshError);
}

}  // namespace
}  // namespace velarium::membrane
