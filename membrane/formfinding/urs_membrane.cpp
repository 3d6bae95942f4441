#include "membrane/formfinding/urs_membrane.hpp"

#include "membrane/formfinding/surface_stress.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <stdexcept>

namespace velarium::membrane {
namespace {

// ∂N/∂ξ and weight of integration point p.
void shapeDerivatives(UrsTriangle, int, Eigen::Matrix<double, 3, 2>& dN, double& w) {
  dN << -1, -1, 1, 0, 0, 1;
  w = 0.5;
}

void shapeDerivatives(UrsQuad, int p, Eigen::Matrix<double, 4, 2>& dN, double& w) {
  const double g = 1.0 / std::sqrt(3.0);
  const double xi = (p == 0 || p == 3) ? -g : g;
  const double eta = (p < 2) ? -g : g;
  // Nodes counter-clockwise at (-1,-1), (1,-1), (1,1), (-1,1).
  dN << -(1 - eta), -(1 - xi), (1 - eta), -(1 + xi), (1 + eta), (1 + xi), -(1 + eta), (1 - xi);
  dN *= 0.25;
  w = 1.0;
}

}  // namespace

template <class Shape>
UrsReference<Shape> ursReference(const UrsNodes<Shape>& X, const Eigen::Vector3d& warp) {
  UrsReference<Shape> ref;
  for (int p = 0; p < Shape::points; ++p) {
    Eigen::Matrix<double, Shape::nodes, 2> dNdxi;
    double w = 0;
    shapeDerivatives(Shape{}, p, dNdxi, w);
    const Eigen::Matrix<double, 3, 2> G = X * dNdxi;  // covariant base vectors
    Eigen::Vector3d n = G.col(0).cross(G.col(1));
    const double jac = n.norm();
    if (!(jac > 1e-14 * G.squaredNorm())) throw std::domain_error("zero-area element");
    n /= jac;
    Eigen::Vector3d t1 = warp - warp.dot(n) * n;
    if (t1.norm() < 1e-6 * warp.norm()) t1 = G.col(0);  // warp normal to the surface
    t1.normalize();
    auto& point = ref.points[p];
    point.frame.col(0) = t1;
    point.frame.col(1) = n.cross(t1);
    point.frame.col(2) = n;
    const Eigen::Matrix2d J = point.frame.template leftCols<2>().transpose() * G;  // ∂y/∂ξ
    point.dNdy = dNdxi * J.inverse();
    point.dA = J.determinant() * w;
    if (!(point.dA > 0)) throw std::domain_error("folded element");
    ref.area += point.dA;
  }
  return ref;
}

template <class Shape>
void ursInternal(const UrsReference<Shape>& ref, const UrsNodes<Shape>& x, const Eigen::Matrix2d& sigma,
                 double lambda, UrsVector<Shape>& f, UrsMatrix<Shape>* K) {
  constexpr int n = Shape::nodes;
  f.setZero();
  if (K) K->setZero();
  for (const auto& p : ref.points) {
    const Eigen::Matrix<double, 3, 2> F = x * p.dNdy;
    const Eigen::Matrix2d C = F.transpose() * F;
    Eigen::Matrix3d D;
    const Eigen::Vector3d S = ursStress(C, sigma, lambda, K ? &D : nullptr);
    Eigen::Matrix2d Sm;
    Sm << S[0], S[2], S[2], S[1];
    // B_I maps δx_I to the Voigt strain variation [δE11, δE22, 2δE12].
    std::array<Eigen::Matrix3d, n> B;
    for (int I = 0; I < n; ++I) {
      const double g1 = p.dNdy(I, 0), g2 = p.dNdy(I, 1);
      B[I].row(0) = g1 * F.col(0).transpose();
      B[I].row(1) = g2 * F.col(1).transpose();
      B[I].row(2) = g2 * F.col(0).transpose() + g1 * F.col(1).transpose();
      f.template segment<3>(3 * I) += p.dA * (F * Sm * p.dNdy.row(I).transpose());
    }
    if (!K) continue;
    for (int I = 0; I < n; ++I) {
      for (int J = 0; J < n; ++J) {
        // Geometric part: the stress acting on the rotation of the element.
        const double geo = p.dNdy.row(I) * Sm * p.dNdy.row(J).transpose();
        Eigen::Matrix3d block = geo * Eigen::Matrix3d::Identity();
        if (lambda != 0) block += B[I].transpose() * D * B[J];
        K->template block<3, 3>(3 * I, 3 * J) += p.dA * block;
      }
    }
  }
}

template UrsReference<UrsTriangle> ursReference<UrsTriangle>(const UrsNodes<UrsTriangle>&, const Eigen::Vector3d&);
template UrsReference<UrsQuad> ursReference<UrsQuad>(const UrsNodes<UrsQuad>&, const Eigen::Vector3d&);
template void ursInternal<UrsTriangle>(const UrsReference<UrsTriangle>&, const UrsNodes<UrsTriangle>&,
                                       const Eigen::Matrix2d&, double, UrsVector<UrsTriangle>&,
                                       UrsMatrix<UrsTriangle>*);
template void ursInternal<UrsQuad>(const UrsReference<UrsQuad>&, const UrsNodes<UrsQuad>&, const Eigen::Matrix2d&,
                                   double, UrsVector<UrsQuad>&, UrsMatrix<UrsQuad>*);

}  // namespace velarium::membrane
