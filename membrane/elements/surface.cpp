#include "membrane/elements/surface.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>

namespace velarium::membrane {
namespace {

std::string label(const char* what, int id) {
  return id >= 0 ? std::string(what) + " " + std::to_string(id) : std::string(what);
}

Eigen::Matrix3d cross(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
  return m;
}

}  // namespace

template <class Shape>
SurfaceReference<Shape> surfaceReference(const NodeMatrix<Shape>& X, const Eigen::Vector3d& direction,
                                         const char* what, int id) {
  SurfaceReference<Shape> ref;
  const double size2 = (X.colwise() - X.col(0)).colwise().squaredNorm().maxCoeff();
  Eigen::Vector3d firstNormal = Eigen::Vector3d::Zero();
  const auto& gauss = Shape::stiffnessPoints();
  for (int p = 0; p < Shape::points; ++p) {
    const Eigen::Matrix<double, 3, 2> G = X * gauss[p].dN;
    const Eigen::Vector3d g3 = G.col(0).cross(G.col(1));
    if (!(g3.norm() > 1e-12 * size2))
      throw std::invalid_argument(label(what, id) + " has zero area (its nodes are collinear or coincide)");
    const Eigen::Vector3d n = g3.normalized();
    if (p == 0) firstNormal = n;
    else if (n.dot(firstNormal) <= 0)
      throw std::invalid_argument(label(what, id) + " is folded or inverted (its normal flips inside the element); check the node order");
    Eigen::Vector3d t1 = direction - direction.dot(n) * n;
    if (t1.norm() < 1e-6 * direction.norm() || !(direction.norm() > 0)) t1 = G.col(0);
    t1.normalize();
    const Eigen::Vector3d t2 = n.cross(t1);
    Eigen::Matrix2d J;  // J(α,β) = G_α·t_β
    J << G.col(0).dot(t1), G.col(0).dot(t2), G.col(1).dot(t1), G.col(1).dot(t2);
    auto& rp = ref.points[p];
    rp.dNdy = gauss[p].dN * J.inverse().transpose();
    rp.dA = J.determinant() * gauss[p].weight;
    rp.frame.col(0) = t1;
    rp.frame.col(1) = t2;
    rp.frame.col(2) = n;
    ref.area += rp.dA;
  }
  return ref;
}

template <class Shape>
SurfaceStrain<Shape> surfaceStrain(const ReferencePoint<Shape>& p, const NodeMatrix<Shape>& x) {
  SurfaceStrain<Shape> s;
  s.F = x * p.dNdy;
  s.E << 0.5 * (s.F.col(0).squaredNorm() - 1), 0.5 * (s.F.col(1).squaredNorm() - 1),
      s.F.col(0).dot(s.F.col(1));
  return s;
}

StressPoint sectionStress(const MembraneSection& s, const Eigen::Vector3d& E) {
  if (s.wrinkling) return tensionField(E, s.C, s.prestress, s.wrinklingResidual);
  return {s.C * E + s.prestress, s.C, WrinkleState::taut};
}

template <class Shape>
void surfaceInternal(const SurfaceReference<Shape>& ref, const NodeMatrix<Shape>& x,
                     const MembraneSection& s, ElementVector<Shape>& f, ElementMatrix<Shape>* K,
                     WrinkleState* states) {
  constexpr int n = Shape::nodes;
  f.setZero();
  if (K) K->setZero();
  for (int p = 0; p < Shape::points; ++p) {
    const auto& rp = ref.points[p];
    const SurfaceStrain<Shape> e = surfaceStrain(rp, x);
    const StressPoint sp = sectionStress(s, e.E);
    if (states) states[p] = sp.state;
    const double w = s.thickness * rp.dA;
    Eigen::Matrix<double, 3, 3 * n> B;
    for (int I = 0; I < n; ++I) {
      const double a = rp.dNdy(I, 0), b = rp.dNdy(I, 1);
      B.template block<1, 3>(0, 3 * I) = a * e.F.col(0).transpose();
      B.template block<1, 3>(1, 3 * I) = b * e.F.col(1).transpose();
      B.template block<1, 3>(2, 3 * I) = (a * e.F.col(1) + b * e.F.col(0)).transpose();
    }
    f.noalias() += w * B.transpose() * sp.S;
    if (!K) continue;
    K->noalias() += w * B.transpose() * sp.C * B;
    // Geometric stiffness: S11 a_I a_J + S22 b_I b_J + S12 (a_I b_J + b_I a_J), times I₃.
    const Eigen::Matrix<double, n, n> g =
        sp.S(0) * rp.dNdy.col(0) * rp.dNdy.col(0).transpose() +
        sp.S(1) * rp.dNdy.col(1) * rp.dNdy.col(1).transpose() +
        sp.S(2) * (rp.dNdy.col(0) * rp.dNdy.col(1).transpose() + rp.dNdy.col(1) * rp.dNdy.col(0).transpose());
    for (int I = 0; I < n; ++I)
      for (int J = 0; J < n; ++J)
        K->template block<3, 3>(3 * I, 3 * J).diagonal().array() += w * g(I, J);
  }
}

template <class Shape>
void surfacePressure(const NodeMatrix<Shape>& x, double p, ElementVector<Shape>& f,
                     ElementMatrix<Shape>* dfdx) {
  constexpr int n = Shape::nodes;
  f.setZero();
  if (dfdx) dfdx->setZero();
  for (const auto& gp : Shape::massPoints()) {
    const Eigen::Matrix<double, 3, 2> g = x * gp.dN;
    const Eigen::Vector3d normal = g.col(0).cross(g.col(1));  // area-weighted
    const double w = p * gp.weight;
    for (int I = 0; I < n; ++I) f.template segment<3>(3 * I) += w * gp.value(I) * normal;
    if (!dfdx) continue;
    // d(g1×g2)/dx_J = N_J,η [g1]× − N_J,ξ [g2]×
    const Eigen::Matrix3d c1 = cross(g.col(0)), c2 = cross(g.col(1));
    for (int J = 0; J < n; ++J) {
      const Eigen::Matrix3d dJ = gp.dN(J, 1) * c1 - gp.dN(J, 0) * c2;
      for (int I = 0; I < n; ++I) dfdx->template block<3, 3>(3 * I, 3 * J) += w * gp.value(I) * dJ;
    }
  }
}

template <class Shape>
Eigen::Matrix<double, Shape::nodes, Shape::nodes> surfaceMass(const NodeMatrix<Shape>& X, bool lumped) {
  Eigen::Matrix<double, Shape::nodes, Shape::nodes> m =
      Eigen::Matrix<double, Shape::nodes, Shape::nodes>::Zero();
  for (const auto& gp : Shape::massPoints()) {
    const Eigen::Matrix<double, 3, 2> G = X * gp.dN;
    m += gp.weight * G.col(0).cross(G.col(1)).norm() * gp.value * gp.value.transpose();
  }
  if (lumped) {
    const Eigen::Matrix<double, Shape::nodes, 1> rows = m.rowwise().sum();
    m = rows.asDiagonal();
  }
  return m;
}

#define VELARIUM_SURFACE(Shape)                                                                     \
  template SurfaceReference<Shape> surfaceReference<Shape>(const NodeMatrix<Shape>&,                \
                                                           const Eigen::Vector3d&, const char*, int); \
  template SurfaceStrain<Shape> surfaceStrain<Shape>(const ReferencePoint<Shape>&,                  \
                                                     const NodeMatrix<Shape>&);                     \
  template void surfaceInternal<Shape>(const SurfaceReference<Shape>&, const NodeMatrix<Shape>&,    \
                                       const MembraneSection&, ElementVector<Shape>&,               \
                                       ElementMatrix<Shape>*, WrinkleState*);                       \
  template void surfacePressure<Shape>(const NodeMatrix<Shape>&, double, ElementVector<Shape>&,     \
                                       ElementMatrix<Shape>*);                                      \
  template Eigen::Matrix<double, Shape::nodes, Shape::nodes> surfaceMass<Shape>(const NodeMatrix<Shape>&, bool);

VELARIUM_SURFACE(Triangle)
VELARIUM_SURFACE(Quad)

}  // namespace velarium::membrane
