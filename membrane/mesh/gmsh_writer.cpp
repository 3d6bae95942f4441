#include "membrane/mesh/gmsh_writer.hpp"

#include "membrane/mesh/mesh_error.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>

namespace velarium::membrane {
namespace {

using Tags = std::vector<int>;  // physical tags of one element, sorted

struct Physical {
  int dim;
  int tag;
  std::string name;
};

// Elements grouped by the exact combination of sets they belong to: a Gmsh
// entity carries one list of physical tags, so each combination is an entity.
struct Entity {
  Tags physicals;
  std::vector<int> triangles, quads, lines;
};

// Physical tags of every element, from the sets that list it.
std::vector<Tags> tagsOf(size_t count, const std::map<std::string, std::vector<int>>& sets,
                         const std::map<std::string, int>& tagOf) {
  std::vector<Tags> tags(count);
  for (const auto& [name, members] : sets)
    for (int m : members) tags[m].push_back(tagOf.at(name));
  for (auto& t : tags) {
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
  }
  return tags;
}

}  // namespace

void writeGmsh(const Mesh& mesh, std::ostream& out) {
  std::vector<Physical> physicals;
  std::map<std::string, int> curveTag, surfaceTag, pointTag;
  int next = 1;
  for (const auto& [name, l] : mesh.lineSets) {
    curveTag[name] = next;
    physicals.push_back({1, next++, name});
  }
  std::set<std::string> faceNames;
  for (const auto& [name, t] : mesh.triangleSets) faceNames.insert(name);
  for (const auto& [name, q] : mesh.quadSets) faceNames.insert(name);
  for (const auto& name : faceNames) {
    surfaceTag[name] = next;
    physicals.push_back({2, next++, name});
  }
  // Node sets the reader rebuilds from the element sets need not be written.
  std::map<int, Tags> nodePhysicals;  // node → physical point tags
  for (const auto& [name, nodes] : mesh.nodeSets) {
    std::set<int> derived;
    if (auto it = mesh.lineSets.find(name); it != mesh.lineSets.end())
      for (int l : it->second) derived.insert(mesh.lines[l].begin(), mesh.lines[l].end());
    if (auto it = mesh.triangleSets.find(name); it != mesh.triangleSets.end())
      for (int t : it->second) derived.insert(mesh.triangles[t].begin(), mesh.triangles[t].end());
    if (auto it = mesh.quadSets.find(name); it != mesh.quadSets.end())
      for (int q : it->second) derived.insert(mesh.quads[q].begin(), mesh.quads[q].end());
    if (derived == std::set<int>(nodes.begin(), nodes.end())) continue;
    if (!derived.empty())
      throw MeshError("gmsh writer: node set '" + name +
                      "' differs from the nodes of the element set of the same name; a .msh file "
                      "cannot hold both under one name");
    pointTag[name] = next;
    physicals.push_back({0, next++, name});
    for (int n : nodes) nodePhysicals[n].push_back(pointTag[name]);
  }

  std::map<Tags, Entity> curves, surfaces;
  const auto lineTags = tagsOf(mesh.lines.size(), mesh.lineSets, curveTag);
  const auto triangleTags = tagsOf(mesh.triangles.size(), mesh.triangleSets, surfaceTag);
  const auto quadTags = tagsOf(mesh.quads.size(), mesh.quadSets, surfaceTag);
  for (int l = 0; l < static_cast<int>(mesh.lines.size()); ++l) curves[lineTags[l]].lines.push_back(l);
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
    surfaces[triangleTags[t]].triangles.push_back(t);
  for (int q = 0; q < static_cast<int>(mesh.quads.size()); ++q) surfaces[quadTags[q]].quads.push_back(q);

  out << std::setprecision(17);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << physicals.size() << "\n";
  for (const auto& p : physicals) out << p.dim << " " << p.tag << " \"" << p.name << "\"\n";
  out << "$EndPhysicalNames\n";

  // Bounding boxes are not used by the reader; the mesh box is valid for all.
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  if (!mesh.nodes.empty()) lo = hi = mesh.nodes[0];
  for (const auto& x : mesh.nodes) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  auto box = [&] { return std::to_string(lo.x()) + " " + std::to_string(lo.y()) + " " + std::to_string(lo.z()) + " " +
                          std::to_string(hi.x()) + " " + std::to_string(hi.y()) + " " + std::to_string(hi.z()); };
  auto physList = [](const Tags& t) {
    std::string s = std::to_string(t.size());
    for (int p : t) s += " " + std::to_string(p);
    return s;
  };
  // With no elements at all, the nodes still need an entity to live on.
  const bool needHost = curves.empty() && surfaces.empty();
  out << "$Entities\n" << nodePhysicals.size() << " " << curves.size() << " "
      << surfaces.size() + (needHost ? 1 : 0) << " 0\n";
  int tag = 1;
  for (const auto& [n, t] : nodePhysicals)
    out << tag++ << " " << mesh.nodes[n].x() << " " << mesh.nodes[n].y() << " " << mesh.nodes[n].z()
        << " " << physList(t) << "\n";
  tag = 1;
  for (const auto& [t, e] : curves) out << tag++ << " " << box() << " " << physList(t) << " 0\n";
  tag = 1;
  for (const auto& [t, e] : surfaces) out << tag++ << " " << box() << " " << physList(t) << " 0\n";
  if (needHost) out << tag << " " << box() << " 0 0\n";
  out << "$EndEntities\n";

  // Nodes: those with a physical point on their point entity, all others on
  // the first surface (or curve) entity.
  std::vector<int> rest;
  for (int n = 0; n < static_cast<int>(mesh.nodes.size()); ++n)
    if (!nodePhysicals.count(n)) rest.push_back(n);
  const size_t blocks = nodePhysicals.size() + (rest.empty() ? 0 : 1);
  out << "$Nodes\n" << blocks << " " << mesh.nodes.size() << " 1 " << mesh.nodes.size() << "\n";
  auto writeNode = [&](int n) { out << mesh.nodes[n].x() << " " << mesh.nodes[n].y() << " " << mesh.nodes[n].z() << "\n"; };
  tag = 1;
  for (const auto& [n, t] : nodePhysicals) {
    out << "0 " << tag++ << " 0 1\n" << n + 1 << "\n";
    writeNode(n);
  }
  if (!rest.empty()) {
    const int hostDim = (!surfaces.empty() || needHost) ? 2 : 1;
    out << hostDim << " 1 0 " << rest.size() << "\n";
    for (int n : rest) out << n + 1 << "\n";
    for (int n : rest) writeNode(n);
  }
  out << "$EndNodes\n";

  size_t elementBlocks = nodePhysicals.size(), elements = nodePhysicals.size();
  for (const auto& [t, e] : curves) elementBlocks += 1, elements += e.lines.size();
  for (const auto& [t, e] : surfaces)
    elementBlocks += !e.triangles.empty() + !e.quads.empty(), elements += e.triangles.size() + e.quads.size();
  out << "$Elements\n" << elementBlocks << " " << elements << " 1 " << elements << "\n";
  long long id = 1;
  tag = 1;
  for (const auto& [n, t] : nodePhysicals) out << "0 " << tag++ << " 15 1\n" << id++ << " " << n + 1 << "\n";
  tag = 1;
  for (const auto& [t, e] : curves) {
    out << "1 " << tag++ << " 1 " << e.lines.size() << "\n";
    for (int l : e.lines) out << id++ << " " << mesh.lines[l][0] + 1 << " " << mesh.lines[l][1] + 1 << "\n";
  }
  tag = 1;
  for (const auto& [t, e] : surfaces) {
    if (!e.triangles.empty()) {
      out << "2 " << tag << " 2 " << e.triangles.size() << "\n";
      for (int k : e.triangles) {
        const auto& v = mesh.triangles[k];
        out << id++ << " " << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << "\n";
      }
    }
    if (!e.quads.empty()) {
      out << "2 " << tag << " 3 " << e.quads.size() << "\n";
      for (int k : e.quads) {
        const auto& v = mesh.quads[k];
        out << id++ << " " << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << " " << v[3] + 1 << "\n";
      }
    }
    ++tag;
  }
  out << "$EndElements\n";
}

void writeGmsh(const Mesh& mesh, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw MeshError(file.string() + ": cannot open for writing");
  writeGmsh(mesh, out);
  if (!out) throw MeshError(file.string() + ": write failed (disk full?)");
}

}  // namespace velarium::membrane
