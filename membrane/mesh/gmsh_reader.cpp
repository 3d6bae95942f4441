#include "membrane/mesh/gmsh_reader.hpp"

#include "membrane/mesh/detail/line_tokens.hpp"
#include "membrane/mesh/mesh_error.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <unordered_map>

namespace velarium::membrane {
namespace {

using detail::LineTokens;
using EntityKey = std::pair<int, int>;  // (dimension, entity tag)

struct Reader {
  LineTokens& in;
  Mesh mesh;
  std::map<EntityKey, std::string> physicalNames;  // (dim, physical tag) → name
  std::map<EntityKey, std::vector<int>> entityPhysicals;  // entity → physical tags
  std::unordered_map<long long, int> nodeIndex;           // Gmsh node tag → index
  std::map<std::string, std::set<int>> nodeSets;
  bool haveNodes = false;

  void format() {
    const std::string version = in.next("the format version");
    const long long fileType = in.nextInt("the file type (0 = ASCII)");
    in.next("the data size");
    if (version.rfind("4.1", 0) != 0)
      in.fail("format version " + version +
              " is not supported; velarium reads version 4.1: re-export with "
              "'gmsh -format msh41' or Mesh.MshFileVersion = 4.1");
    if (fileType != 0)
      in.fail("binary .msh is not supported; export ASCII ('-bin' off, Mesh.Binary = 0)");
    expectEnd("$EndMeshFormat");
  }

  void names() {
    const long long n = in.nextInt("the number of physical names");
    for (long long k = 0; k < n; ++k) {
      const int dim = static_cast<int>(in.nextInt("a physical dimension"));
      const int tag = static_cast<int>(in.nextInt("a physical tag"));
      std::string name = in.restOfLine();
      if (name.size() < 2 || name.front() != '"' || name.back() != '"')
        in.fail("expected a quoted physical name, got '" + name + "'");
      physicalNames[{dim, tag}] = name.substr(1, name.size() - 2);
    }
    expectEnd("$EndPhysicalNames");
  }

  void entities() {
    long long count[4];
    for (auto& c : count) c = in.nextInt("an entity count");
    for (int dim = 0; dim < 4; ++dim) {
      for (long long k = 0; k < count[dim]; ++k) {
        const int tag = static_cast<int>(in.nextInt("an entity tag"));
        // A point has its coordinates, higher entities a bounding box.
        for (int c = 0; c < (dim == 0 ? 3 : 6); ++c) in.nextDouble("an entity coordinate");
        const long long np = in.nextInt("the number of physical tags");
        auto& phys = entityPhysicals[{dim, tag}];
        for (long long p = 0; p < np; ++p) phys.push_back(static_cast<int>(in.nextInt("a physical tag")));
        if (dim > 0) {
          const long long nb = in.nextInt("the number of bounding entities");
          for (long long b = 0; b < nb; ++b) in.nextInt("a bounding entity tag");
        }
      }
    }
    expectEnd("$EndEntities");
  }

  void nodes() {
    const long long blocks = in.nextInt("the number of node blocks");
    const long long total = in.nextInt("the number of nodes");
    in.nextInt("the minimum node tag");
    in.nextInt("the maximum node tag");
    std::vector<std::pair<long long, Eigen::Vector3d>> read;
    read.reserve(static_cast<size_t>(total));
    for (long long b = 0; b < blocks; ++b) {
      const int dim = static_cast<int>(in.nextInt("the entity dimension of a node block"));
      in.nextInt("the entity tag of a node block");
      const bool parametric = in.nextInt("the parametric flag") != 0;
      const long long n = in.nextInt("the number of nodes in the block");
      std::vector<long long> tags(static_cast<size_t>(n));
      for (auto& t : tags) t = in.nextInt("a node tag");
      for (long long t : tags) {
        Eigen::Vector3d x;
        for (int c = 0; c < 3; ++c) x[c] = in.nextDouble("a node coordinate");
        if (parametric)
          for (int c = 0; c < dim; ++c) in.nextDouble("a parametric node coordinate");
        if (!nodeIndex.emplace(t, 0).second) in.fail("node tag " + std::to_string(t) + " appears twice");
        read.emplace_back(t, x);
      }
    }
    if (static_cast<long long>(read.size()) != total)
      in.fail("the $Nodes header announces " + std::to_string(total) + " nodes, the blocks hold " +
              std::to_string(read.size()));
    // Nodes are numbered in the order of their tags, not of the blocks, so a
    // file written by writeGmsh (tag = index + 1) reads back unchanged.
    std::sort(read.begin(), read.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    mesh.nodes.reserve(read.size());
    for (const auto& [t, x] : read) {
      nodeIndex[t] = static_cast<int>(mesh.nodes.size());
      mesh.nodes.push_back(x);
    }
    expectEnd("$EndNodes");
    haveNodes = true;
  }

  std::vector<std::string> setNames(int dim, int entity) {
    std::vector<std::string> out;
    const auto it = entityPhysicals.find({dim, entity});
    if (it == entityPhysicals.end()) return out;
    for (int p : it->second) {
      const auto name = physicalNames.find({dim, p});
      out.push_back(name != physicalNames.end()
                        ? name->second
                        : "physical_" + std::to_string(dim) + "_" + std::to_string(p));
    }
    return out;
  }

  int node(long long tag) {
    const auto it = nodeIndex.find(tag);
    if (it == nodeIndex.end()) in.fail("element refers to node tag " + std::to_string(tag) + ", which is not in $Nodes");
    return it->second;
  }

  void elements() {
    if (!haveNodes) in.fail("$Elements comes before $Nodes");
    const long long blocks = in.nextInt("the number of element blocks");
    in.nextInt("the number of elements");
    in.nextInt("the minimum element tag");
    in.nextInt("the maximum element tag");
    for (long long b = 0; b < blocks; ++b) {
      const int dim = static_cast<int>(in.nextInt("the entity dimension of an element block"));
      const int entity = static_cast<int>(in.nextInt("the entity tag of an element block"));
      const int type = static_cast<int>(in.nextInt("the element type"));
      const long long n = in.nextInt("the number of elements in the block");
      const std::vector<std::string> sets = setNames(dim, entity);
      int nodesPer = 0;
      switch (type) {
        case 15: nodesPer = 1; break;  // point
        case 1: nodesPer = 2; break;   // 2-node line
        case 2: nodesPer = 3; break;   // 3-node triangle
        case 3: nodesPer = 4; break;   // 4-node quadrangle
        default:
          in.fail("element type " + std::to_string(type) +
                  " is not supported; velarium reads points (15), 2-node lines (1), "
                  "3-node triangles (2) and 4-node quads (3): mesh with Mesh.ElementOrder = 1 "
                  "and a surface mesh only");
      }
      for (long long e = 0; e < n; ++e) {
        in.nextInt("an element tag");
        int v[4];
        for (int k = 0; k < nodesPer; ++k) v[k] = node(in.nextInt("an element node tag"));
        std::map<std::string, std::vector<int>>* elementSets = nullptr;
        int index = 0;
        if (type == 1) {
          index = static_cast<int>(mesh.lines.size());
          mesh.lines.push_back({v[0], v[1]});
          elementSets = &mesh.lineSets;
        } else if (type == 2) {
          index = static_cast<int>(mesh.triangles.size());
          mesh.triangles.push_back({v[0], v[1], v[2]});
          elementSets = &mesh.triangleSets;
        } else if (type == 3) {
          index = static_cast<int>(mesh.quads.size());
          mesh.quads.push_back({v[0], v[1], v[2], v[3]});
          elementSets = &mesh.quadSets;
        }
        for (const auto& name : sets) {
          if (elementSets) (*elementSets)[name].push_back(index);
          nodeSets[name].insert(v, v + nodesPer);
        }
      }
    }
    expectEnd("$EndElements");
  }

  void expectEnd(const char* marker) {
    const std::string t = in.next(marker);
    if (t != marker) in.fail(std::string("expected ") + marker + ", got '" + t + "'");
  }

  void run() {
    bool haveFormat = false;
    while (in.more()) {
      const std::string section = in.next("a section");
      if (section == "$MeshFormat") {
        format();
        haveFormat = true;
        continue;
      }
      if (!haveFormat) in.fail("expected $MeshFormat first, got '" + section + "': is this a Gmsh .msh file?");
      if (section == "$PhysicalNames") names();
      else if (section == "$Entities") entities();
      else if (section == "$Nodes") nodes();
      else if (section == "$Elements") elements();
      else if (section.size() > 1 && section[0] == '$') in.skipTo("$End" + section.substr(1));
      else in.fail("expected a section such as $Nodes, got '" + section + "'");
    }
    if (!haveFormat) in.fail("empty file: no $MeshFormat section");
    if (!haveNodes) in.fail("no $Nodes section");
    for (auto& [name, nodes] : nodeSets) mesh.nodeSets[name].assign(nodes.begin(), nodes.end());
  }
};

}  // namespace

Mesh readGmsh(std::istream& stream, const std::string& source) {
  LineTokens tokens(stream, source);
  Reader reader{tokens, {}, {}, {}, {}, {}};
  reader.run();
  return std::move(reader.mesh);
}

Mesh readGmsh(const std::filesystem::path& file) {
  std::ifstream stream(file);
  if (!stream) throw MeshError(file.string() + ": cannot open the mesh file (does it exist and is it readable?)");
  return readGmsh(stream, file.string());
}

}  // namespace velarium::membrane
