#pragma once
// Lagrangian markers on a surface. Seeding subdivides every element so that
// neighbouring markers are at most `ratio` cells apart; each marker keeps its
// element and local coordinates, so update() re-evaluates it on a moved
// surface and loads go back to the element nodes with the same shape functions.
//
// Local coordinates: triangles barycentric (N = 1 - xi - eta, xi, eta);
// quads bilinear on [-1, 1]^2 (N_a = (1 + xi xi_a)(1 + eta eta_a) / 4).
#include "ibm/surface.hpp"

#include <array>
#include <vector>

namespace velarium::ibm {

// Shape-function values of element `element` at (xi, eta): 3 for a
// triangle, 4 for a quad (the 4th is 0 for triangles); nodes() the node ids.
std::array<double, 4> shapeFunctions(const Surface& s, int element, double xi, double eta);
std::array<int, 4> elementNodes(const Surface& s, int element);  // -1 as the 4th of a triangle

class Markers {
 public:
  Markers() = default;
  // ratio: largest marker spacing in cells. Throws io::InputError above 2
  // (the kernel then no longer closes the surface) or for ratio <= 0.
  Markers(const Surface& surface, double ratio);

  // Positions, velocities, normals and areas from the surface in its current
  // configuration (same topology as at seeding).
  void update(const Surface& surface);

  int size() const { return int(element.size()); }

  // Per marker, lattice units.
  std::vector<std::array<double, 3>> position;
  std::vector<std::array<double, 3>> velocity;
  std::vector<std::array<double, 3>> normal;  // unit
  std::vector<double> area;                   // weight: sum over markers = surface area
  std::vector<int> element;
  std::vector<std::array<double, 2>> local;   // (xi, eta)
  // Force density on the fluid (force per volume, lattice units) from the
  // last forcing; the fluid gets force[m] * area[m], the structure minus that.
  std::vector<std::array<double, 3>> force;

 private:
  // Share of the element each marker stands for: 1/m^2 of a triangle's
  // area, or dxi*deta of a quad's parametric square (times |x_xi x x_eta|).
  std::vector<double> share_;
};

}  // namespace velarium::ibm
