#include "membrane/mesh/detail/sets.hpp"

#include <set>

namespace velarium::membrane::detail {

std::vector<int> unionOf(const Mesh& mesh, std::initializer_list<std::string> names) {
  std::set<int> all;
  for (const auto& name : names) {
    const auto it = mesh.nodeSets.find(name);
    if (it != mesh.nodeSets.end()) all.insert(it->second.begin(), it->second.end());
  }
  return {all.begin(), all.end()};
}

std::vector<int> nodesOfLines(const Mesh& mesh, const std::vector<int>& lines) {
  std::set<int> nodes;
  for (int l : lines) nodes.insert(mesh.lines[l].begin(), mesh.lines[l].end());
  return {nodes.begin(), nodes.end()};
}

}  // namespace velarium::membrane::detail
