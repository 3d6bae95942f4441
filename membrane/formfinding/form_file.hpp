#pragma once
// The form-found state in HDF5, so later runs (statics, dynamics, the
// coupled run) start from the prestressed reference without repeating the
// form finding. Collective over `comm` (io::H5File); the mesh is replicated,
// rank 0 writes it, every rank reads all of it.
//
// Layout: /nodes [N][3] (m); /triangles [T][3], /quads [Q][4], /lines [L][2]
// (node indices, int64); /triangle_stress [T][6], /quad_stress [Q][6]
// (t1x t1y t1z n11 n22 n12: local frame axis and Cauchy surface stress in
// N/m); /line_force [L] (N); /sets/{node,triangle,quad,line}/NAME (int64),
// names listed in the attribute "names" of each /sets/KIND group (empty
// arrays are left out and read back empty); root
// attributes format = "velarium.formfinding", version, iterations,
// converged, residual.
#include "membrane/formfinding/form_finder.hpp"

#include <mpi.h>

#include <filesystem>

namespace velarium::membrane {

// Throws std::runtime_error naming the file (and std::invalid_argument for
// set names that cannot be HDF5 names: containing '/' or a newline).
void saveFormFound(const FormFindingResult& result, const std::filesystem::path& file, MPI_Comm comm);

// The saved state as a result (shapeChange empty). Throws std::runtime_error
// naming the file if it is not a velarium form-finding file.
FormFindingResult loadFormFound(const std::filesystem::path& file, MPI_Comm comm);

}  // namespace velarium::membrane
