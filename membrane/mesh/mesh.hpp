#pragma once
// A membrane surface mesh as it comes from a generator, a Gmsh file or CGAL:
// geometry and connectivity only, no material or physics. membrane::Model is
// built from it; ibm::Markers are seeded on it.
#include <Eigen/Core>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace velarium::membrane {

struct Mesh {
  std::vector<Eigen::Vector3d> nodes;          // positions in m
  std::vector<std::array<int, 3>> triangles;   // node indices, counter-clockwise seen from +normal
  std::vector<std::array<int, 4>> quads;       // node indices, counter-clockwise seen from +normal
  std::vector<std::array<int, 2>> lines;       // cables, struts, edges
  // Named sets (Gmsh physical groups, generator edges such as "boundary",
  // "corner_1", "edge_cable"): indices into nodes / triangles / quads / lines.
  std::map<std::string, std::vector<int>> nodeSets;
  std::map<std::string, std::vector<int>> triangleSets;
  std::map<std::string, std::vector<int>> quadSets;
  std::map<std::string, std::vector<int>> lineSets;
};

}  // namespace velarium::membrane
