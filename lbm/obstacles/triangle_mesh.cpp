#include "lbm/obstacles/triangle_mesh.hpp"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace velarium::lbm {

std::array<double, 3> TriangleMesh::lower() const {
  std::array<double, 3> lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::max()};
  for (const auto& p : points)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]);
  return lo;
}

std::array<double, 3> TriangleMesh::upper() const {
  std::array<double, 3> hi{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(),
                           std::numeric_limits<double>::lowest()};
  for (const auto& p : points)
    for (int a = 0; a < 3; ++a) hi[a] = std::max(hi[a], p[a]);
  return hi;
}

double TriangleMesh::signedVolume() const {
  double v = 0;
  for (const auto& t : triangles) {
    const auto &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6;
}

TriangleMesh readTriangleMesh(const std::filesystem::path& file) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polygons;
  std::string ext = file.extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".stl" && ext != ".obj") throw std::runtime_error(file.string() + " is not an .stl or .obj file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + " cannot be opened");
  bool ok = false;
  try {
    ok = ext == ".stl" ? CGAL::IO::read_STL(in, pts, polygons) : CGAL::IO::read_OBJ(in, pts, polygons);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + " cannot be read as " + ext.substr(1) + ": " + e.what());
  }
  if (!ok || polygons.empty())
    throw std::runtime_error(file.string() + " cannot be read as " + ext.substr(1) + " (malformed or empty)");
  TriangleMesh m;
  std::map<std::array<double, 3>, int> index;  // merge coincident vertices (STL repeats them per facet)
  std::vector<int> id(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::array<double, 3> p{pts[i].x(), pts[i].y(), pts[i].z()};
    auto [it, fresh] = index.emplace(p, int(m.points.size()));
    if (fresh) m.points.push_back(p);
    id[i] = it->second;
  }
  for (const auto& poly : polygons)
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)  // fan: polygons of OBJ files
      m.triangles.push_back({id[poly[0]], id[poly[k]], id[poly[k + 1]]});
  if (m.triangles.empty()) throw std::runtime_error(file.string() + " holds no triangles");
  return m;
}

std::optional<std::string> openEdgesProblem(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  long open = 0, over = 0;
  for (const auto& [edge, n] : uses) {
    if (n == 1) ++open;
    else if (n > 2) ++over;
  }
  if (open == 0 && over == 0) return std::nullopt;
  return "is not a closed surface: " + std::to_string(open) + " edges belong to one triangle only and " +
         std::to_string(over) + " to more than two (inside and outside are undefined; close the mesh)";
}

void writeTriangleMesh(const TriangleMesh& mesh, const std::filesystem::path& file, MeshFileFormat format) {
  using Point = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point> pts;
  pts.reserve(mesh.points.size());
  for (const auto& p : mesh.points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  // The file-name overloads open the stream in the mode the format needs.
  const auto precision = CGAL::parameters::stream_precision(17);
  const bool ok = format == MeshFileFormat::Obj
                      ? CGAL::IO::write_OBJ(file.string(), pts, triangles, precision)
                      : CGAL::IO::write_STL(file.string(), pts, triangles,
                                            precision.use_binary_mode(format == MeshFileFormat::BinaryStl));
  if (!ok) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace velarium::lbm
