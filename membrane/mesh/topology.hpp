#pragma once
// Edge topology of a surface mesh: boundary edges and orientation
// consistency. The generators and readers promise counter-clockwise elements
// seen from the +normal side; these functions are how that promise is checked.
#include "membrane/mesh/mesh.hpp"

#include <array>
#include <string>
#include <vector>

namespace velarium::membrane {

// Edges used by exactly one triangle or quad, directed as in that element
// (so a consistently oriented disc gives a counter-clockwise boundary loop).
std::vector<std::array<int, 2>> boundaryEdges(const Mesh& mesh);

// Nodes on boundary edges, sorted.
std::vector<int> boundaryNodes(const Mesh& mesh);

// True if every interior edge is traversed in opposite directions by its two
// elements and no edge has more than two: the surface is an orientable
// manifold and all normals point to the same side.
bool consistentlyOriented(const Mesh& mesh);

// Throws MeshError naming `source` and the first bad element: node index out
// of range, repeated node, or (near) zero area relative to the mesh size.
void checkElements(const Mesh& mesh, const std::string& source);

}  // namespace velarium::membrane
