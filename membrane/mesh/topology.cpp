#include "membrane/mesh/topology.hpp"

#include "membrane/mesh/measure.hpp"
#include "membrane/mesh/mesh_error.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <span>

namespace velarium::membrane {
namespace {

// Directed edges of all faces, keyed by the undirected pair; the value lists
// the directions found (+1: stored order is (min,max), -1: reversed).
std::map<std::array<int, 2>, std::vector<int>> edgeUses(const Mesh& mesh) {
  std::map<std::array<int, 2>, std::vector<int>> uses;
  auto add = [&](std::span<const int> face) {
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      uses[{std::min(a, b), std::max(a, b)}].push_back(a < b ? +1 : -1);
    }
  };
  for (const auto& t : mesh.triangles) add(t);
  for (const auto& q : mesh.quads) add(q);
  return uses;
}

}  // namespace

std::vector<std::array<int, 2>> boundaryEdges(const Mesh& mesh) {
  std::vector<std::array<int, 2>> edges;
  for (const auto& [key, dirs] : edgeUses(mesh))
    if (dirs.size() == 1) edges.push_back(dirs[0] > 0 ? key : std::array<int, 2>{key[1], key[0]});
  return edges;
}

std::vector<int> boundaryNodes(const Mesh& mesh) {
  std::set<int> nodes;
  for (const auto& e : boundaryEdges(mesh)) nodes.insert(e.begin(), e.end());
  return {nodes.begin(), nodes.end()};
}

bool consistentlyOriented(const Mesh& mesh) {
  for (const auto& [key, dirs] : edgeUses(mesh)) {
    if (dirs.size() > 2) return false;
    if (dirs.size() == 2 && dirs[0] == dirs[1]) return false;
  }
  return true;
}

void checkElements(const Mesh& mesh, const std::string& source) {
  const int n = static_cast<int>(mesh.nodes.size());
  // Zero area is judged against the mean element size, so the check works in
  // any unit and for any mesh size.
  const size_t faces = mesh.triangles.size() + mesh.quads.size();
  auto check = [&](std::span<const int> e, const char* kind, int index) {
    for (size_t k = 0; k < e.size(); ++k) {
      if (e[k] < 0 || e[k] >= n)
        throw MeshError(source + ": " + kind + " " + std::to_string(index) + " refers to node " +
                        std::to_string(e[k]) + ", but the mesh has nodes 0.." +
                        std::to_string(n - 1));
      for (size_t l = 0; l < k; ++l)
        if (e[l] == e[k])
          throw MeshError(source + ": " + kind + " " + std::to_string(index) + " uses node " +
                          std::to_string(e[k]) + " twice (degenerate element)");
    }
  };
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) check(mesh.triangles[t], "triangle", t);
  for (int q = 0; q < static_cast<int>(mesh.quads.size()); ++q) check(mesh.quads[q], "quad", q);
  for (int l = 0; l < static_cast<int>(mesh.lines.size()); ++l) check(mesh.lines[l], "line", l);
  if (faces == 0) return;
  const double mean = surfaceArea(mesh) / static_cast<double>(faces);
  const double tiny = 1e-10 * mean;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
    if (triangleAreaVector(mesh, t).norm() <= tiny)
      throw MeshError(source + ": triangle " + std::to_string(t) + " has zero area (nodes " +
                      std::to_string(mesh.triangles[t][0]) + ", " + std::to_string(mesh.triangles[t][1]) +
                      ", " + std::to_string(mesh.triangles[t][2]) + " are collinear)");
  for (int q = 0; q < static_cast<int>(mesh.quads.size()); ++q)
    if (quadArea(mesh, q) <= tiny)
      throw MeshError(source + ": quad " + std::to_string(q) + " has zero area");
}

}  // namespace velarium::membrane
