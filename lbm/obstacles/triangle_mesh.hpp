#pragma once
// A triangle surface read from an STL or OBJ file (via CGAL's polygon-soup
// readers), with coincident vertices merged so that closedness can be
// checked edge by edge. Coordinates as in the file (the caller scales).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace velarium::lbm {

struct TriangleMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;

  std::array<double, 3> lower() const;  // bounding box
  std::array<double, 3> upper() const;
  // Enclosed volume by the divergence theorem (sign follows the orientation).
  double signedVolume() const;
};

// Throws std::runtime_error naming the file when it cannot be read or
// holds no triangles.
TriangleMesh readTriangleMesh(const std::filesystem::path& file);

// Empty when every edge is shared by exactly two triangles (a closed
// surface, so inside and outside are defined); else what is wrong.
std::optional<std::string> openEdgesProblem(const TriangleMesh& mesh);

// Writes the mesh as ASCII STL, binary STL (float vertices) or OBJ, with
// CGAL's writers (used by tests and validations to build inputs).
enum class MeshFileFormat { AsciiStl, BinaryStl, Obj };
void writeTriangleMesh(const TriangleMesh& mesh, const std::filesystem::path& file, MeshFileFormat format);

}  // namespace velarium::lbm
