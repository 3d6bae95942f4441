#include "membrane/formfinding/detail/urs_setup.hpp"

#include "membrane/formfinding/urs_membrane.hpp"
#include "membrane/mesh/measure.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

namespace velarium::membrane::detail {
namespace {

template <class Sets>
std::string namesOf(const Sets& sets) {
  std::string s;
  for (const auto& [name, members] : sets) s += (s.empty() ? "" : ", ") + ("'" + name + "'");
  return s.empty() ? "none" : s;
}

}  // namespace

UrsSetup ursSetup(const Mesh& mesh, const FormFindingOptions& o) {
  if (!(o.lambda >= 0 && o.lambda < 1))
    throw std::invalid_argument("form finding: lambda = " + std::to_string(o.lambda) +
                                " is outside [0, 1); 0 is the most stable choice");
  if (!(o.tolerance > 0) || o.maxIterations < 1 || o.newtonStepsPerUpdate < 1 || o.regularization < 0)
    throw std::invalid_argument("form finding: tolerance must be > 0, maxIterations and newtonStepsPerUpdate >= 1, "
                                "regularization >= 0");
  if (mesh.triangles.empty() && mesh.quads.empty() && o.cableForce.empty())
    throw std::invalid_argument("form finding: the mesh has no membrane elements and no cable forces are given");
  UrsSetup s;
  auto& L = s.loading;
  L.lambda = o.lambda;
  L.triangleSigma.assign(mesh.triangles.size(), o.stress.matrix());
  L.triangleWarp.assign(mesh.triangles.size(), o.stress.warp);
  L.quadSigma.assign(mesh.quads.size(), o.stress.matrix());
  L.quadWarp.assign(mesh.quads.size(), o.stress.warp);
  s.allIsotropic = o.stress.isIsotropic();
  double stressScale = std::max({std::abs(o.stress.n11), std::abs(o.stress.n22), std::abs(o.stress.n12)});
  for (const auto& [name, stress] : o.stressBySet) {
    const auto t = mesh.triangleSets.find(name);
    const auto q = mesh.quadSets.find(name);
    if (t == mesh.triangleSets.end() && q == mesh.quadSets.end())
      throw std::invalid_argument("form finding: stress given for unknown element set '" + name +
                                  "'; triangle sets: " + namesOf(mesh.triangleSets) +
                                  ", quad sets: " + namesOf(mesh.quadSets));
    if (t != mesh.triangleSets.end())
      for (int e : t->second) L.triangleSigma[e] = stress.matrix(), L.triangleWarp[e] = stress.warp;
    if (q != mesh.quadSets.end())
      for (int e : q->second) L.quadSigma[e] = stress.matrix(), L.quadWarp[e] = stress.warp;
    s.allIsotropic = s.allIsotropic && stress.isIsotropic();
    stressScale = std::max({stressScale, std::abs(stress.n11), std::abs(stress.n22), std::abs(stress.n12)});
  }
  L.lineForce.assign(mesh.lines.size(), 0.0);
  double cableScale = 0;
  for (const auto& [name, force] : o.cableForce) {
    const auto it = mesh.lineSets.find(name);
    if (it == mesh.lineSets.end())
      throw std::invalid_argument("form finding: cable force given for unknown line set '" + name +
                                  "'; line sets: " + namesOf(mesh.lineSets));
    for (int l : it->second) L.lineForce[l] = force;
    cableScale = std::max(cableScale, std::abs(force));
  }
  s.fixed.assign(mesh.nodes.size(), 0);
  for (const auto& name : o.fixed) {
    const auto it = mesh.nodeSets.find(name);
    if (it == mesh.nodeSets.end())
      throw std::invalid_argument("form finding: unknown node set '" + name + "' to fix; node sets: " +
                                  namesOf(mesh.nodeSets));
    for (int n : it->second) s.fixed[n] = 1;
  }
  Eigen::Vector3d lo = mesh.nodes.at(0), hi = mesh.nodes.at(0);
  for (const auto& x : mesh.nodes) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  s.size = (hi - lo).norm();
  s.forceScale = std::max(stressScale * s.size, cableScale);
  if (!(s.forceScale > 0)) s.forceScale = 1;
  return s;
}

void addTangentialSprings(const Mesh& reference, double alpha, const std::vector<Eigen::Vector3d>& X,
                          const std::vector<Eigen::Vector3d>& x, const std::vector<int>& dof,
                          Eigen::VectorXd& R, std::vector<Eigen::Triplet<double>>& K) {
  const std::vector<Eigen::Vector3d> normals = nodeNormals(reference);
  std::vector<double> diag(X.size(), 0.0);
  for (const auto& t : K)
    if (t.row() == t.col()) diag[t.row() / 3] += t.value() / 3;
  for (size_t n = 0; n < X.size(); ++n) {
    if (dof[3 * n] < 0) continue;
    const Eigen::Vector3d& nn = normals[n];
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - nn * nn.transpose();
    const double k = alpha * diag[n];
    R.segment<3>(3 * static_cast<Eigen::Index>(n)) += k * P * (x[n] - X[n]);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        K.emplace_back(3 * n + a, 3 * n + b, k * P(a, b));  // zeros too: a fixed pattern
  }
}

void ursStressOutput(const Mesh& shape, const UrsSetup& setup, FormFindingResult& result) {
  auto frameOf = [](const Eigen::Vector3d& normal, const Eigen::Vector3d& warp, const Eigen::Vector3d& edge) {
    Eigen::Vector3d t1 = warp - warp.dot(normal) * normal;
    if (t1.norm() < 1e-6 * warp.norm()) t1 = edge;
    return Eigen::Vector3d(t1.normalized());
  };
  const auto& L = setup.loading;
  for (size_t e = 0; e < shape.triangles.size(); ++e) {
    const auto& t = shape.triangles[e];
    const Eigen::Vector3d edge = shape.nodes[t[1]] - shape.nodes[t[0]];
    const Eigen::Vector3d n = triangleAreaVector(shape, static_cast<int>(e)).normalized();
    result.triangleStress.push_back({frameOf(n, L.triangleWarp[e], edge), L.triangleSigma[e](0, 0),
                                     L.triangleSigma[e](1, 1), L.triangleSigma[e](0, 1)});
  }
  for (size_t e = 0; e < shape.quads.size(); ++e) {
    const auto& q = shape.quads[e];
    const Eigen::Vector3d edge = shape.nodes[q[1]] - shape.nodes[q[0]];
    const Eigen::Vector3d n = quadAreaVector(shape, static_cast<int>(e)).normalized();
    result.quadStress.push_back({frameOf(n, L.quadWarp[e], edge), L.quadSigma[e](0, 0), L.quadSigma[e](1, 1),
                                 L.quadSigma[e](0, 1)});
  }
  result.lineForce = L.lineForce;
}

}  // namespace velarium::membrane::detail
