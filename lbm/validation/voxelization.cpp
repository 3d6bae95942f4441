// A sphere of diameter 20 cells, as a closed triangle mesh (a subdivided
// icosahedron written to STL, read back and turned into a level set by
// OpenVDB) and as the exact primitive: the volume of the cells marked solid
// (centre inside) against 4/3 pi r^3, within 1 %. The mesh is inscribed in
// the sphere, so its own enclosed volume is checked too (to 0.2 %). The
// same mesh written as binary STL and as OBJ must read back closed, with
// every triangle and the same volume.
#include "lbm/obstacles/obstacle_set.hpp"
#include "lbm/obstacles/triangle_mesh.hpp"
#include "lbm/validation/checks.hpp"
#include "lbm/validation/support.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <unistd.h>

namespace velarium::lbm::validation {

namespace {

// Unit icosahedron subdivided `levels` times, vertices pushed to the sphere.
TriangleMesh icosphere(const std::array<double, 3>& c, double r, int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriangleMesh m;
  m.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  auto normalize = [](std::array<double, 3> p) {
    const double l = std::hypot(p[0], p[1], p[2]);
    return std::array<double, 3>{p[0] / l, p[1] / l, p[2] / l};
  };
  for (auto& p : m.points) p = normalize(p);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> mid;
    auto middle = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const auto &p = m.points[a], &q = m.points[b];
      m.points.push_back(normalize({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
      return mid[key] = int(m.points.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& tri : m.triangles) {
      const int a = middle(tri[0], tri[1]), b = middle(tri[1], tri[2]), d = middle(tri[2], tri[0]);
      next.push_back({tri[0], a, d});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], d, b});
      next.push_back({a, b, d});
    }
    m.triangles = std::move(next);
  }
  for (auto& p : m.points) p = {c[0] + r * p[0], c[1] + r * p[1], c[2] + r * p[2]};
  return m;
}

double solidVolume(const ObstacleSet& set, long cells) {
  long inside = 0;
  for (long z = 0; z < cells; ++z)
    for (long y = 0; y < cells; ++y)
      for (long x = 0; x < cells; ++x) inside += set.insideAt(set.centre({x, y, z})) >= 0;
  return double(inside) * std::pow(set.dx(), 3);
}

}  // namespace

std::vector<io::CheckResult> voxelization(const io::ValidationOptions& options) {
  const std::string name = "voxelization";
  std::vector<io::CheckResult> out;
  const double dx = 0.05, diameter = 20 * dx, r = diameter / 2;
  const long cells = 32;
  // Off the cell lattice on purpose, so the count is not helped by symmetry.
  const std::array<double, 3> c{0.8137, 0.7929, 0.8061};
  const double exact = 4.0 / 3.0 * M_PI * r * r * r;

  int rank = 0;
  MPI_Comm_rank(options.comm, &rank);
  const auto file = std::filesystem::temp_directory_path() /
                    ("velarium_sphere_" + std::to_string(::getpid()) + "_" + std::to_string(rank) + ".stl");
  const TriangleMesh written = icosphere(c, r, 5);  // 20480 triangles: 0.05 % inscribed deficit
  writeTriangleMesh(written, file, MeshFileFormat::AsciiStl);
  auto mesh = std::make_shared<TriangleMesh>(readTriangleMesh(file));
  std::filesystem::remove(file);
  out.push_back(boundCheck(name, "sphere STL is closed (0 = yes)", openEdgesProblem(*mesh) ? 1.0 : 0.0, 0.0));
  out.push_back(io::relativeCheck(name, "enclosed volume of the STL sphere vs 4/3 pi r^3", std::abs(mesh->signedVolume()),
                                  exact, 0.002));
  // The other two file formats read back to the same closed surface (binary
  // STL holds float vertices: its volume to 1e-6).
  for (const auto& [format, tolerance] : {std::pair{MeshFileFormat::BinaryStl, 1e-6}, std::pair{MeshFileFormat::Obj, 1e-12}}) {
    const auto other = std::filesystem::path(file).replace_extension(format == MeshFileFormat::Obj ? ".obj" : ".b.stl");
    writeTriangleMesh(written, other, format);
    const TriangleMesh back = readTriangleMesh(other);
    std::filesystem::remove(other);
    const std::string label = format == MeshFileFormat::Obj ? "OBJ" : "binary STL";
    out.push_back(boundCheck(name, "sphere " + label + " is closed with all 20480 triangles (0 = yes)",
                             openEdgesProblem(back) || back.triangles.size() != written.triangles.size() ? 1.0 : 0.0,
                             0.0));
    out.push_back(io::relativeCheck(name, "enclosed volume of the " + label + " sphere vs the ASCII STL's",
                                    std::abs(back.signedVolume()), std::abs(mesh->signedVolume()), tolerance));
  }

  Obstacle meshSphere;
  meshSphere.name = "mesh";
  meshSphere.kind = ObstacleKind::Mesh;
  meshSphere.mesh = mesh;
  const ObstacleSet fromMesh({meshSphere}, {0, 0, 0}, dx);
  out.push_back(io::relativeCheck(name, "D=20 cells: solid cells of the STL sphere (OpenVDB level set) vs 4/3 pi r^3",
                                  solidVolume(fromMesh, cells), exact, 0.01));

  Obstacle primitive;
  primitive.name = "primitive";
  primitive.kind = ObstacleKind::Sphere;
  primitive.center = c;
  primitive.radius = r;
  const ObstacleSet fromPrimitive({primitive}, {0, 0, 0}, dx);
  out.push_back(io::relativeCheck(name, "D=20 cells: solid cells of the sphere primitive vs 4/3 pi r^3",
                                  solidVolume(fromPrimitive, cells), exact, 0.01));

  // Wall fractions: the wall points q along links must lie on the sphere.
  double worst = 0;
  for (long x = 0; x < cells; ++x) {
    const auto a = fromPrimitive.centre({x, 16, 16}), b = fromPrimitive.centre({x + 1, 16, 16});
    if (fromPrimitive.distance(0, a) > 0 && fromPrimitive.distance(0, b) < 0) {
      const double q = fromPrimitive.wallFraction(0, a, b);
      const double qm = fromMesh.wallFraction(0, a, b);
      worst = std::max(worst, std::abs(q - qm));
      const std::array<double, 3> w{a[0] + q * dx, a[1], a[2]};
      worst = std::max(worst, std::abs(fromPrimitive.distance(0, w)) / dx);
    }
  }
  out.push_back(boundCheck(name, "wall fraction q: primitive exact on the surface, mesh level set within 0.05",
                           worst, 0.05));
  return out;
}

}  // namespace velarium::lbm::validation
