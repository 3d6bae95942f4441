#pragma once
// Plane polygon checks for the planform mesher: CGAL would fail obscurely on
// a self-intersecting outline, so it is refused first with the sides named.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace velarium::membrane::detail {

// Shoelace area, positive for counter-clockwise vertices.
double signedArea(const std::vector<Eigen::Vector2d>& polygon);

// Throws MeshError ("<what>: ...") for fewer than 3 vertices, repeated
// vertices, zero area or two sides that cross or touch.
void checkSimplePolygon(const std::vector<Eigen::Vector2d>& polygon, const std::string& what);

}  // namespace velarium::membrane::detail
