#include "membrane/mesh/planform.hpp"

#include "membrane/mesh/detail/polygon.hpp"
#include "membrane/mesh/mesh_error.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace velarium::membrane {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

// CGAL's shape bound 0.125 is a smallest angle of about 20.6° (sin²α =
// 0.125): near the largest for which Delaunay refinement is guaranteed to
// terminate, so elements are as good as a safe bound allows.
constexpr double shapeBound = 0.125;

}  // namespace

Mesh planform(const PlanformOptions& o) {
  const auto& poly = o.polygon;
  detail::checkSimplePolygon(poly, "planform");
  if (!(o.edgeLength > 0))
    throw MeshError("planform: edgeLength must be positive, got " + std::to_string(o.edgeLength) + " m");
  // An equilateral triangle of edge h has area 0.433 h²; refuse a request
  // that would make a mesh far beyond what a membrane model uses.
  const double estimate = std::abs(detail::signedArea(poly)) / (0.2 * o.edgeLength * o.edgeLength);
  if (estimate > 2e7)
    throw MeshError("planform: edgeLength " + std::to_string(o.edgeLength) +
                    " m would give about " + std::to_string(static_cast<long long>(estimate)) +
                    " triangles; use a larger edgeLength");

  CDT cdt;
  std::vector<CDT::Vertex_handle> corners;
  for (const auto& p : poly) corners.push_back(cdt.insert(CDT::Point(p.x(), p.y())));
  for (size_t k = 0; k < poly.size(); ++k) cdt.insert_constraint(corners[k], corners[(k + 1) % poly.size()]);
  // No seeds: the domain is the region enclosed by the constraints.
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(shapeBound, o.edgeLength));

  Mesh mesh;
  std::map<CDT::Vertex_handle, int> index;
  auto nodeOf = [&](CDT::Vertex_handle v) {
    const auto [it, fresh] = index.emplace(v, static_cast<int>(mesh.nodes.size()));
    if (fresh) {
      const double x = v->point().x(), y = v->point().y();
      mesh.nodes.emplace_back(x, y, o.height ? o.height(x, y) : 0.0);
    }
    return it->second;
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    // CGAL faces are counter-clockwise in the plane.
    mesh.triangles.push_back({nodeOf(f->vertex(0)), nodeOf(f->vertex(1)), nodeOf(f->vertex(2))});
  }

  // Boundary nodes per polygon side, ordered by their position along it.
  const double tol = 1e-9 * o.edgeLength;
  std::vector<std::vector<std::pair<double, int>>> onSide(poly.size());
  for (const auto& [v, n] : index) {
    const Eigen::Vector2d x(v->point().x(), v->point().y());
    for (size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector2d a = poly[k], b = poly[(k + 1) % poly.size()];
      const double len = (b - a).norm();
      const double s = (x - a).dot(b - a) / len;
      const double d = std::abs((b - a).x() * (x - a).y() - (b - a).y() * (x - a).x()) / len;
      if (d <= tol && s >= -tol && s <= len + tol) onSide[k].push_back({s, n});
    }
  }
  for (size_t k = 0; k < poly.size(); ++k) {
    const std::string name = "edge_" + std::to_string(k + 1);
    auto& side = onSide[k];
    std::sort(side.begin(), side.end());
    auto& nodes = mesh.nodeSets[name];
    for (const auto& [s, n] : side) nodes.push_back(n);
    for (size_t s = 0; s + 1 < nodes.size(); ++s) {
      mesh.lineSets[name].push_back(static_cast<int>(mesh.lines.size()));
      mesh.lineSets["edge_cable"].push_back(static_cast<int>(mesh.lines.size()));
      mesh.lines.push_back({nodes[s], nodes[s + 1]});
    }
    mesh.nodeSets["corner_" + std::to_string(k + 1)] = {index.at(corners[k])};
  }
  std::vector<int> boundary;
  for (const auto& side : onSide)
    for (const auto& [s, n] : side) boundary.push_back(n);
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  mesh.nodeSets["boundary"] = boundary;
  return mesh;
}

}  // namespace velarium::membrane
