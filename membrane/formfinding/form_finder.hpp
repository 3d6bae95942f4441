#pragma once
// URS form finding: the shape of a membrane (with cables) that carries a
// prescribed surface stress and cable forces in equilibrium, found by the
// Updated Reference Strategy (Bletzinger & Ramm 1999; Wüchner & Bletzinger
// 2005). Each iteration takes the current shape as the reference, solves the
// λ-blended equilibrium of surface_stress.hpp (a linear problem for λ = 0),
// and stops when the shape no longer changes.
#include "membrane/formfinding/surface_stress.hpp"
#include "membrane/mesh/mesh.hpp"

#include <map>
#include <string>
#include <vector>

namespace velarium::membrane {

struct FormFindingOptions {
  SurfaceStress stress = SurfaceStress::isotropic(1.0);  // N/m, on every element...
  std::map<std::string, SurfaceStress> stressBySet;      // ...unless in one of these triangle/quad sets
  std::map<std::string, double> cableForce;              // line set → force in N; other lines carry none
  std::vector<std::string> fixed;                        // node sets held at their initial positions
  // Homotopy parameter in [0, 1): 0 is the most stable (a Laplace problem
  // per step), larger values converge in fewer steps where the shape allows.
  double lambda = 0.0;
  int maxIterations = 500;
  // Converged when no node moves more than tolerance × (mesh bounding-box
  // diagonal) in one update of the reference, counting movement normal to
  // the surface and, on its boundary, across the boundary line. Sliding
  // along either is not counted: it changes the mesh, not the shape, and
  // decays far slower (the catenoid's neck is fixed to 1e-6 after ~15
  // updates while its rows still creep along the meridian for hundreds).
  double tolerance = 1e-7;
  int newtonStepsPerUpdate = 1;  // equilibrium iterations per reference update
  // Tangential springs α·k (k: the node's own stiffness) tying each node to
  // its reference position, projected on the surface: they slow in-plane
  // mesh drift and vanish at convergence, so they do not change the shape.
  double regularization = 0.0;
  // Mesh control: interior nodes move along their normal only (nodes on the
  // boundary stay free, so edge cables can pull in). An anisotropic stress
  // is in in-plane equilibrium only on special surfaces; elsewhere the free
  // mesh drifts within the surface without end. With this on, the shape is
  // balanced normal to the surface and the in-plane balance is given up.
  bool normalOnly = false;
};

// Cauchy surface stress of one element of the found shape, N/m, in its
// local frame (t1 along the projected warp direction, t2 = n × t1).
struct ElementStress {
  Eigen::Vector3d t1;
  double n11 = 0, n22 = 0, n12 = 0;
};

struct FormFindingResult {
  Mesh mesh;  // the input mesh at the found shape
  std::vector<ElementStress> triangleStress, quadStress;
  std::vector<double> lineForce;    // N per line (0 where no cable force was given)
  std::vector<double> shapeChange;  // per iteration, relative to the mesh size
  int iterations = 0;
  bool converged = false;
  double residual = 0;  // final out-of-balance force, relative to stress × size
};

// Throws std::invalid_argument for unknown set names or λ outside [0, 1),
// and std::runtime_error naming the node or element for an unconstrained
// node, a folded element or a singular system.
FormFindingResult findForm(const Mesh& initial, const FormFindingOptions& options);

}  // namespace velarium::membrane
