#pragma once
// Small helpers the generators share to build named sets.
#include "membrane/mesh/mesh.hpp"

#include <initializer_list>
#include <string>
#include <vector>

namespace velarium::membrane::detail {

// Sorted union of existing node sets, without duplicates.
std::vector<int> unionOf(const Mesh& mesh, std::initializer_list<std::string> names);

// Sorted, unique node indices of the given lines.
std::vector<int> nodesOfLines(const Mesh& mesh, const std::vector<int>& lines);

}  // namespace velarium::membrane::detail
