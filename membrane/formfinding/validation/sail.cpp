#include "membrane/formfinding/validation/sail.hpp"

#include "membrane/formfinding/form_finder.hpp"
#include "membrane/mesh/sail.hpp"

#include <Eigen/Geometry>

#include <string>

namespace velarium::membrane {
namespace {

// Mean curvature of a polyline from the circles through each three
// consecutive nodes (Menger curvature 4·area / product of the sides), which
// does not depend on how the nodes are spaced along the arc.
double meanCurvature(const Mesh& m, const std::vector<int>& nodes) {
  double sum = 0;
  int count = 0;
  for (size_t k = 1; k + 1 < nodes.size(); ++k) {
    const Eigen::Vector3d& a = m.nodes[nodes[k - 1]];
    const Eigen::Vector3d& b = m.nodes[nodes[k]];
    const Eigen::Vector3d& c = m.nodes[nodes[k + 1]];
    const double area2 = (b - a).cross(c - a).norm();
    sum += 2 * area2 / ((b - a).norm() * (c - b).norm() * (c - a).norm());
    ++count;
  }
  return count ? sum / count : 0;
}

}  // namespace

std::vector<io::CheckResult> sailValidation(const io::ValidationOptions& options) {
  const std::string name = "sail";
  const double n = 1.0;  // N/m
  const double S = 1.5;  // N: arcs of radius 1.5 m over chords of about 1.1 m
  SailOptions s;
  s.corners = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0.5), Eigen::Vector3d(1, 1, 0),
               Eigen::Vector3d(0, 1, 0.5)};
  s.n12 = s.n23 = options.full ? 32 : 16;
  FormFindingOptions o;
  o.stress = SurfaceStress::isotropic(n);
  o.cableForce = {{"edge_cable", S}};
  o.fixed = {"corner_1", "corner_2", "corner_3", "corner_4"};
  o.maxIterations = 2000;
  const FormFindingResult r = findForm(fourPointSail(s), o);

  const std::string mesh = std::to_string(s.n12) + "x" + std::to_string(s.n23);
  std::vector<io::CheckResult> checks;
  checks.push_back({name, "URS converged (" + mesh + ", " + std::to_string(r.iterations) + " updates)",
                    r.converged ? 1.0 : 0.0, 1.0, r.converged ? 0.0 : 1.0, 0.0, r.converged});
  for (int k = 1; k <= 4; ++k) {
    const std::string edge = "edge_" + std::to_string(k);
    const double kappa = meanCurvature(r.mesh, r.mesh.nodeSets.at(edge));
    checks.push_back(io::relativeCheck(name, "radius of " + edge + " cable, S/n (" + mesh + ")",
                                       kappa > 0 ? 1 / kappa : 0, S / n, 0.02));
  }
  return checks;
}

}  // namespace velarium::membrane
