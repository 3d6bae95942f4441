#include "membrane/model/stresses.hpp"

#include "membrane/elements/cable.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace velarium::membrane {
namespace {

// Cauchy stress σ = F·S·Fᵀ / j on the current surface (j = area stretch),
// as principal values in the current tangent plane.
PointStress cauchy(const Eigen::Matrix<double, 3, 2>& F, const StressPoint& sp) {
  PointStress out;
  out.pk2 = sp.S;
  out.state = sp.state;
  Eigen::Matrix2d S;
  S << sp.S(0), sp.S(2), sp.S(2), sp.S(1);
  const Eigen::Vector3d normal = F.col(0).cross(F.col(1));
  const double j = normal.norm();
  const Eigen::Matrix3d sigma = F * S * F.transpose() / j;
  Eigen::Matrix<double, 3, 2> Q;
  Q.col(0) = F.col(0).normalized();
  Q.col(1) = normal.normalized().cross(Q.col(0));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(Q.transpose() * sigma * Q);
  out.principal << eig.eigenvalues()(1), eig.eigenvalues()(0);
  out.direction = Q * eig.eigenvectors().col(1);
  return out;
}

template <class Shape>
void collect(const Model& model, const std::vector<SurfaceElement<Shape>>& elements, const Eigen::VectorXd& u,
             int offset, std::vector<PointStress>& out) {
  NodeMatrix<Shape> x;
  for (size_t e = 0; e < elements.size(); ++e) {
    const auto& el = elements[e];
    for (int I = 0; I < Shape::nodes; ++I) x.col(I) = model.reference()[el.nodes[I]] + u.segment<3>(3 * el.nodes[I]);
    for (const auto& rp : el.ref.points) {
      const SurfaceStrain<Shape> s = surfaceStrain<Shape>(rp, x);
      out.push_back(cauchy(s.F, sectionStress(model.membraneSections()[el.section], s.E)));
      out.back().element = offset + static_cast<int>(e);
    }
  }
}

}  // namespace

std::vector<PointStress> surfaceStresses(const Model& model, const Eigen::VectorXd& u) {
  model.check();
  std::vector<PointStress> out;
  out.reserve(model.triangles().size() + 4 * model.quads().size());
  collect(model, model.triangles(), u, 0, out);
  collect(model, model.quads(), u, static_cast<int>(model.triangles().size()), out);
  return out;
}

std::vector<double> cableForces(const Model& model, const Eigen::VectorXd& u) {
  std::vector<double> out;
  out.reserve(model.cables().size());
  for (const auto& c : model.cables()) {
    const Eigen::Vector3d x1 = model.reference()[c.nodes[0]] + u.segment<3>(3 * c.nodes[0]);
    const Eigen::Vector3d x2 = model.reference()[c.nodes[1]] + u.segment<3>(3 * c.nodes[1]);
    out.push_back(cableForce(model.cableSections()[c.section], c.length, x1, x2) * (x2 - x1).norm() / c.length);
  }
  return out;
}

}  // namespace velarium::membrane
