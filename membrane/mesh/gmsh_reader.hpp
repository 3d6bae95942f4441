#pragma once
// Reader for Gmsh .msh files, format version 4.1, ASCII (what Gmsh 4 writes
// by default). Reads nodes, 2-node lines, 3-node triangles, 4-node quads and
// point elements; physical groups become named sets:
//   physical point   → node set
//   physical curve   → line set, and a node set of its nodes (for supports)
//   physical surface → triangle and/or quad set, and a node set of its nodes
// Unnamed groups are called "physical_<dim>_<tag>". Elements of other types
// (second order, volumes) are refused rather than silently dropped. Sections
// the reader does not need ($NodeData, $Periodic, ...) are skipped.
//
// Errors are MeshError with "file:line: what was expected, what was found".
#include "membrane/mesh/mesh.hpp"

#include <filesystem>
#include <istream>
#include <string>

namespace velarium::membrane {

Mesh readGmsh(const std::filesystem::path& file);

// `source` names the stream in error messages.
Mesh readGmsh(std::istream& in, const std::string& source);

}  // namespace velarium::membrane
