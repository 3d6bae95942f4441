// URS stress, membrane element and cable: consistency at the converged state
// (F = I gives the prescribed stress for every λ) and tangents against
// central finite differences of the internal force.
#include "membrane/formfinding/surface_stress.hpp"
#include "membrane/formfinding/urs_cable.hpp"
#include "membrane/formfinding/urs_membrane.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

namespace velarium::membrane {
namespace {

TEST(UrsStress, IsThePrescribedStressWhenTheShapeStops) {
  const Eigen::Matrix2d sigma = (Eigen::Matrix2d() << 3.0, 0.4, 0.4, 1.5).finished();
  for (double lambda : {0.0, 0.3, 0.9}) {
    const Eigen::Vector3d S = ursStress(Eigen::Matrix2d::Identity(), sigma, lambda, nullptr);
    EXPECT_NEAR(S[0], 3.0, 1e-14);
    EXPECT_NEAR(S[1], 1.5, 1e-14);
    EXPECT_NEAR(S[2], 0.4, 1e-14);
  }
}

TEST(UrsStress, IsotropicPullBackIsJTimesInverseC) {
  Eigen::Matrix2d C;
  C << 1.3, 0.2, 0.2, 0.8;
  const Eigen::Vector3d S = ursStress(C, 2.0 * Eigen::Matrix2d::Identity(), 1.0 - 1e-15, nullptr);
  const Eigen::Matrix2d expected = 2.0 * std::sqrt(C.determinant()) * C.inverse();
  EXPECT_NEAR(S[0], expected(0, 0), 1e-12);
  EXPECT_NEAR(S[1], expected(1, 1), 1e-12);
  EXPECT_NEAR(S[2], expected(0, 1), 1e-12);
}

TEST(UrsStress, RefusesFoldedElements) {
  Eigen::Matrix2d C;
  C << 1.0, 2.0, 2.0, 1.0;  // det < 0
  EXPECT_THROW(ursStress(C, Eigen::Matrix2d::Identity(), 0.5, nullptr), std::domain_error);
}

// Relative difference of the analytic tangent from central differences of f.
template <class Shape>
double tangentError(double lambda, const Eigen::Matrix2d& sigma) {
  UrsNodes<Shape> X, x;
  if constexpr (Shape::nodes == 3) {
    X << 0, 1.0, 0.2, 0, 0.1, 0.9, 0, 0.05, 0.1;
  } else {
    X << 0, 1.0, 1.1, -0.1, 0, 0.0, 0.9, 1.0, 0, 0.1, 0.2, 0.05;
  }
  // A current shape well away from the reference: stretched, sheared, lifted.
  Eigen::Matrix3d A;
  A << 1.2, 0.1, 0.0, -0.05, 0.9, 0.1, 0.2, 0.1, 1.0;
  x = A * X;
  x(2, 1) += 0.1;
  const auto ref = ursReference<Shape>(X, Eigen::Vector3d(1, 0.3, 0));
  UrsVector<Shape> f, fp, fm;
  UrsMatrix<Shape> K;
  ursInternal<Shape>(ref, x, sigma, lambda, f, &K);
  UrsMatrix<Shape> Kfd;
  const double h = 1e-6;
  for (int j = 0; j < 3 * Shape::nodes; ++j) {
    UrsNodes<Shape> xp = x, xm = x;
    xp(j % 3, j / 3) += h;
    xm(j % 3, j / 3) -= h;
    ursInternal<Shape>(ref, xp, sigma, lambda, fp, nullptr);
    ursInternal<Shape>(ref, xm, sigma, lambda, fm, nullptr);
    Kfd.col(j) = (fp - fm) / (2 * h);
  }
  return (K - Kfd).norm() / Kfd.norm();
}

TEST(UrsMembrane, TangentMatchesFiniteDifferences) {
  const Eigen::Matrix2d iso = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d aniso = (Eigen::Matrix2d() << 3.0, 0.4, 0.4, 1.5).finished();
  for (double lambda : {0.0, 0.5, 0.9}) {
    for (const auto& sigma : {iso, aniso}) {
      EXPECT_LT(tangentError<UrsTriangle>(lambda, sigma), 1e-6) << lambda;
      EXPECT_LT(tangentError<UrsQuad>(lambda, sigma), 1e-6) << lambda;
    }
  }
}

TEST(UrsMembrane, ForceIsTheAreaGradientForIsotropicStressOnTheReference) {
  // At x = X with σ = n·I, f_I = n ∂A/∂x_I = n/2 · normal × (opposite edge).
  UrsNodes<UrsTriangle> X;
  X << 0, 2.0, 0.5, 0, 0, 1.5, 0, 0.3, 0.2;
  const auto ref = ursReference<UrsTriangle>(X, Eigen::Vector3d::UnitX());
  UrsVector<UrsTriangle> f;
  ursInternal<UrsTriangle>(ref, X, 2.0 * Eigen::Matrix2d::Identity(), 0.0, f, nullptr);
  const Eigen::Vector3d normal = (X.col(1) - X.col(0)).cross(X.col(2) - X.col(0)).normalized();
  for (int I = 0; I < 3; ++I) {
    const Eigen::Vector3d edge = X.col((I + 2) % 3) - X.col((I + 1) % 3);
    EXPECT_TRUE(f.segment<3>(3 * I).isApprox(2.0 * 0.5 * normal.cross(edge), 1e-12)) << I;
  }
}

TEST(UrsCable, TangentMatchesFiniteDifferences) {
  const Eigen::Vector3d X1(0, 0, 0), X2(1, 0.2, 0.1);
  const Eigen::Vector3d x1(0.1, -0.1, 0), x2(1.3, 0.1, 0.4);
  for (double lambda : {0.0, 0.5, 0.99}) {
    UrsCableVector f, fp, fm;
    UrsCableMatrix K, Kfd;
    ursCable(X1, X2, x1, x2, 5.0, lambda, f, &K);
    for (int j = 0; j < 6; ++j) {
      Eigen::Vector3d p1 = x1, p2 = x2, m1 = x1, m2 = x2;
      (j < 3 ? p1 : p2)[j % 3] += 1e-6;
      (j < 3 ? m1 : m2)[j % 3] -= 1e-6;
      ursCable(X1, X2, p1, p2, 5.0, lambda, fp, nullptr);
      ursCable(X1, X2, m1, m2, 5.0, lambda, fm, nullptr);
      Kfd.col(j) = (fp - fm) / 2e-6;
    }
    EXPECT_LT((K - Kfd).norm() / Kfd.norm(), 1e-8) << lambda;
  }
  // At the reference the force is N along the cable whatever λ.
  UrsCableVector f;
  ursCable(X1, X2, X1, X2, 5.0, 0.3, f, nullptr);
  EXPECT_NEAR(f.tail<3>().norm(), 5.0, 1e-12);
}

}  // namespace
}  // namespace velarium::membrane
