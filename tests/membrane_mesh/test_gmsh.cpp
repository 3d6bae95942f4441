// Gmsh .msh 4.1 reader and writer: a hand-written file, a round trip of a
// generated mesh, and the messages for bad input.
#include "membrane/mesh/gmsh_reader.hpp"
#include "membrane/mesh/gmsh_writer.hpp"
#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/mesh_error.hpp"
#include "membrane/mesh/sail.hpp"
#include "membrane_mesh/mesh_checks.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace velarium::membrane {
namespace {

// Two triangles and one quad (unit square + unit square beside it), an edge
// cable along y = 0 and a fixed corner, as Gmsh 4.11 writes them (node tags
// deliberately not starting at 1 and not contiguous).
const char* const smallFile = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
4
0 10 "anchor"
1 11 "edge cable"
2 12 "fabric"
2 13 "panel"
$EndPhysicalNames
$Entities
1 1 2 0
1 0 0 0 1 10
1 0 0 0 2 0 0 1 11 2 1 -2
1 0 0 0 1 1 0 1 12 0
2 1 0 0 2 1 0 1 13 0
$EndEntities
$Nodes
3 6 5 20
0 1 0 1
5
0 0 0
1 1 0 1
7
1 0 0
2 1 0 4
20
8
9
10
2 0 0
1 1 0
0 1 0
2 1 0
$EndNodes
$Elements
4 6 1 6
0 1 15 1
1 5
1 1 1 2
2 5 7
3 7 20
2 1 2 2
4 5 7 8
5 5 8 9
2 2 3 1
6 7 20 10 8
$EndElements
$NodeData
1
"ignored"
$EndNodeData
)";

std::filesystem::path writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(GmshReader, ReadsNodesElementsAndPhysicalGroups) {
  const Mesh m = readGmsh(writeFile("velarium_small.msh", smallFile));
  EXPECT_EQ(m.nodes.size(), 6u);
  EXPECT_EQ(m.lines.size(), 2u);
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.quads.size(), 1u);
  EXPECT_NEAR(surfaceArea(m), 2.0, 1e-12);
  EXPECT_EQ(m.nodeSets.at("anchor"), std::vector<int>{0});
  EXPECT_EQ(m.lineSets.at("edge cable"), (std::vector<int>{0, 1}));
  // Nodes are numbered by tag: 5, 7, 8, 9, 10, 20 → 0..5.
  EXPECT_EQ(m.nodeSets.at("edge cable"), (std::vector<int>{0, 1, 5}));
  EXPECT_EQ(m.triangleSets.at("fabric"), (std::vector<int>{0, 1}));
  EXPECT_EQ(m.quadSets.at("panel"), std::vector<int>{0});
  EXPECT_EQ(m.nodeSets.at("panel").size(), 4u);
  EXPECT_TRUE(m.nodes[m.quads[0][2]].isApprox(Eigen::Vector3d(2, 1, 0)));
  for (const auto& n : nodeNormals(m)) EXPECT_NEAR(n.z(), 1.0, 1e-12);
  test::expectWellFormed(m);
}

TEST(GmshWriter, RoundTripKeepsGeometryAndSets) {
  SailOptions o;
  o.n12 = 5;
  o.n23 = 3;
  Mesh original = fourPointSail(o);
  original.triangleSets["fabric"] = {0, 1, 2, 3};
  const auto path = std::filesystem::temp_directory_path() / "velarium_roundtrip.msh";
  writeGmsh(original, path);
  const Mesh back = readGmsh(path);
  ASSERT_EQ(back.nodes.size(), original.nodes.size());
  for (size_t k = 0; k < back.nodes.size(); ++k) EXPECT_EQ(back.nodes[k], original.nodes[k]);
  EXPECT_EQ(back.lines.size(), original.lines.size());
  EXPECT_EQ(back.triangles.size(), original.triangles.size());
  EXPECT_NEAR(surfaceArea(back), surfaceArea(original), 1e-14);
  // Elements may come back grouped by set, so compare the sets as geometry.
  for (const auto& [name, nodes] : original.nodeSets) {
    ASSERT_TRUE(back.nodeSets.count(name)) << name;
    std::vector<int> a = nodes, b = back.nodeSets.at(name);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << name;
  }
  for (const auto& [name, lines] : original.lineSets)
    EXPECT_EQ(back.lineSets.at(name).size(), lines.size()) << name;
  EXPECT_EQ(back.triangleSets.at("fabric").size(), 4u);
  test::expectWellFormed(back);
}

// The message must name the file and the line, and say what was wrong.
void expectError(const std::string& text, const std::string& needle) {
  const auto path = writeFile("velarium_bad.msh", text);
  try {
    readGmsh(path);
    ADD_FAILURE() << "no error for: " << needle;
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

TEST(GmshReader, BadInputNamesFileLineAndProblem) {
  std::string text = smallFile;
  expectError(std::string(text).replace(text.find("2 0 0\n"), 5, "2 x 0"), ":31: expected a node coordinate");
  expectError(std::string(text).replace(text.find("4.1 0 8"), 7, "2.2 0 8"), ":2: format version 2.2");
  expectError(std::string(text).replace(text.find("4.1 0 8"), 7, "4.1 1 8"), "binary");
  expectError(std::string(text).replace(text.find("2 1 2 2"), 7, "2 1 9 2"), "element type 9");
  expectError(std::string(text).replace(text.find("5 5 8 9"), 7, "5 5 8 99"), "node tag 99");
  expectError(text.substr(0, text.find("$Elements") + 20), "unexpected end of file");
  expectError("hello\n", ":1: expected $MeshFormat first");
  EXPECT_THROW(readGmsh(std::filesystem::path("/nonexistent/velarium.msh")), MeshError);
}

}  // namespace
}  // namespace velarium::membrane
