#include "membrane/mesh/measure.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace velarium::membrane {

Eigen::Vector3d triangleAreaVector(const Mesh& mesh, int t) {
  const auto& e = mesh.triangles[t];
  const Eigen::Vector3d& a = mesh.nodes[e[0]];
  return 0.5 * (mesh.nodes[e[1]] - a).cross(mesh.nodes[e[2]] - a);
}

Eigen::Vector3d quadAreaVector(const Mesh& mesh, int q) {
  const auto& e = mesh.quads[q];
  return 0.5 * (mesh.nodes[e[2]] - mesh.nodes[e[0]]).cross(mesh.nodes[e[3]] - mesh.nodes[e[1]]);
}

double quadArea(const Mesh& mesh, int q) {
  const auto& e = mesh.quads[q];
  const Eigen::Vector3d& x0 = mesh.nodes[e[0]];
  const Eigen::Vector3d& x1 = mesh.nodes[e[1]];
  const Eigen::Vector3d& x2 = mesh.nodes[e[2]];
  const Eigen::Vector3d& x3 = mesh.nodes[e[3]];
  const double g = 1.0 / std::sqrt(3.0);
  double area = 0;
  for (double xi : {-g, g}) {
    for (double eta : {-g, g}) {
      // Derivatives of the bilinear map on [-1,1]²; weight 1 per point.
      const Eigen::Vector3d dxi = 0.25 * ((1 - eta) * (x1 - x0) + (1 + eta) * (x2 - x3));
      const Eigen::Vector3d deta = 0.25 * ((1 - xi) * (x3 - x0) + (1 + xi) * (x2 - x1));
      area += dxi.cross(deta).norm();
    }
  }
  return area;
}

double surfaceArea(const Mesh& mesh) {
  double area = 0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t)
    area += triangleAreaVector(mesh, t).norm();
  for (int q = 0; q < static_cast<int>(mesh.quads.size()); ++q) area += quadArea(mesh, q);
  return area;
}

std::vector<Eigen::Vector3d> nodeNormals(const Mesh& mesh) {
  std::vector<Eigen::Vector3d> n(mesh.nodes.size(), Eigen::Vector3d::Zero());
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const Eigen::Vector3d a = triangleAreaVector(mesh, t);
    for (int k : mesh.triangles[t]) n[k] += a;
  }
  for (int q = 0; q < static_cast<int>(mesh.quads.size()); ++q) {
    const Eigen::Vector3d a = quadAreaVector(mesh, q);
    for (int k : mesh.quads[q]) n[k] += a;
  }
  for (auto& v : n) {
    const double len = v.norm();
    if (len > 0) v /= len;
  }
  return n;
}

}  // namespace velarium::membrane
