#pragma once
// Writer for Gmsh .msh 4.1 ASCII: a mesh (a generated one, a form-found
// shape) can be opened in Gmsh and read back by readGmsh with its sets.
// Element sets become physical curves/surfaces; node sets that are not simply
// the nodes of the element set of the same name become physical points (one
// point entity per node, since a Gmsh point entity holds one node).
#include "membrane/mesh/mesh.hpp"

#include <filesystem>
#include <ostream>

namespace velarium::membrane {

void writeGmsh(const Mesh& mesh, std::ostream& out);
void writeGmsh(const Mesh& mesh, const std::filesystem::path& file);

}  // namespace velarium::membrane
