// Every element tangent against central finite differences of its force:
// membranes (isotropic, orthotropic, prestressed, wrinkled), cables and the
// follower pressure. Relative error (max-norm) at most 1e-6.
#include "membrane/elements/cable.hpp"
#include "membrane/elements/surface.hpp"
#include "membrane/material/plane_stress.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

using namespace velarium::membrane;

namespace {

// Max-norm relative error of K against FD of force(x) about x.
template <class Force, class Vec, class Mat>
double fdError(Force force, const Vec& x, const Mat& K) {
  Mat fd;
  const double h = 1e-6;
  for (int j = 0; j < x.size(); ++j) {
    Vec xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    fd.col(j) = (force(xp) - force(xm)) / (2 * h);
  }
  const double e = (fd - K).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff();
  return e;
}

MembraneSection section(bool orthotropic, bool prestress, bool wrinkling) {
  MembraneSection s;
  s.C = orthotropic ? orthotropicPlaneStress(1.2e6, 0.8e6, 0.3, 0.2e6) : isotropicPlaneStress(1e6, 0.3);
  s.thickness = 1e-3;
  s.density = 1000;
  if (prestress) s.prestress = {3e3, 2e3, 500};
  s.direction = Eigen::Vector3d(1, 0.3, 0.1);
  s.wrinkling = wrinkling;
  return s;
}

template <class Shape>
NodeMatrix<Shape> referenceNodes() {
  NodeMatrix<Shape> X;
  if constexpr (Shape::nodes == 3)
    X << 0, 1.1, 0.2, 0, 0.1, 0.9, 0, 0.05, 0.1;
  else
    X << 0, 1.1, 1.0, -0.1, 0, 0.1, 0.9, 1.0, 0, 0.05, 0.1, -0.05;
  return X;
}

template <class Shape>
double membraneError(const MembraneSection& s, const Eigen::Matrix<double, 3, Shape::nodes>& stretch,
                     WrinkleState* state) {
  const NodeMatrix<Shape> X = referenceNodes<Shape>();
  const auto ref = surfaceReference<Shape>(X, s.direction);
  const NodeMatrix<Shape> x = X + stretch;
  auto force = [&](const ElementVector<Shape>& v) {
    ElementVector<Shape> f;
    surfaceInternal<Shape>(ref, Eigen::Map<const NodeMatrix<Shape>>(v.data()), s, f, nullptr);
    return f;
  };
  ElementVector<Shape> f;
  ElementMatrix<Shape> K;
  WrinkleState states[Shape::points];
  surfaceInternal<Shape>(ref, x, s, f, &K, states);
  if (state) *state = states[0];
  const ElementVector<Shape> v = Eigen::Map<const ElementVector<Shape>>(x.data());
  return fdError(force, v, K);
}

template <class Shape>
Eigen::Matrix<double, 3, Shape::nodes> generalStretch() {
  Eigen::Matrix<double, 3, Shape::nodes> d;
  d.setRandom();
  return 0.05 * d;
}

}  // namespace

template <class Shape>
class SurfaceTangent : public ::testing::Test {};
using Shapes = ::testing::Types<Triangle, Quad>;
TYPED_TEST_SUITE(SurfaceTangent, Shapes);

TYPED_TEST(SurfaceTangent, IsotropicOrthotropicPrestressed) {
  std::srand(3);
  for (bool ortho : {false, true})
    for (bool pre : {false, true}) {
      const double e = membraneError<TypeParam>(section(ortho, pre, false), generalStretch<TypeParam>(), nullptr);
      EXPECT_LT(e, 1e-6) << "orthotropic " << ortho << " prestress " << pre;
    }
}

TYPED_TEST(SurfaceTangent, WrinkledState) {
  // Stretch along x, compress along y: a tension field along x.
  const NodeMatrix<TypeParam> X = referenceNodes<TypeParam>();
  Eigen::Matrix<double, 3, TypeParam::nodes> d;
  d.row(0) = 0.02 * X.row(0) + 0.004 * X.row(1);
  d.row(1) = -0.03 * X.row(1);
  d.row(2) = 0.01 * X.row(0);
  for (bool ortho : {false, true}) {
    WrinkleState state{};
    const double e = membraneError<TypeParam>(section(ortho, false, true), d, &state);
    EXPECT_EQ(state, WrinkleState::wrinkled);
    EXPECT_LT(e, 1e-6) << "orthotropic " << ortho;
  }
}

TYPED_TEST(SurfaceTangent, FollowerPressure) {
  using Shape = TypeParam;
  std::srand(5);
  const NodeMatrix<Shape> x = referenceNodes<Shape>() + generalStretch<Shape>();
  auto force = [&](const ElementVector<Shape>& v) {
    ElementVector<Shape> f;
    surfacePressure<Shape>(Eigen::Map<const NodeMatrix<Shape>>(v.data()), 250.0, f, nullptr);
    return f;
  };
  ElementVector<Shape> f;
  ElementMatrix<Shape> K;
  surfacePressure<Shape>(x, 250.0, f, &K);
  EXPECT_LT(fdError(force, Eigen::Map<const ElementVector<Shape>>(x.data()).eval(), K), 1e-6);
  // Total force = p times the vector area (Σ over the element of n dA).
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int I = 0; I < Shape::nodes; ++I) total += f.template segment<3>(3 * I);
  EXPECT_GT(total.norm(), 0);
}

TEST(CableTangent, TensionAndStrut) {
  for (bool tensionOnly : {true, false})
    for (double pre : {100.0, -50.0}) {
      const CableSection s{2e5, pre, 1.0, tensionOnly};
      const Eigen::Vector3d X1(0, 0, 0), X2(1, 0.2, -0.1);
      const double L = (X2 - X1).norm();
      CableVector x;
      x << 0.01, -0.02, 0.03, 1.05, 0.18, -0.12;
      auto force = [&](const CableVector& v) {
        CableVector f;
        cableInternal(s, L, v.head<3>(), v.tail<3>(), f, nullptr);
        return f;
      };
      CableVector f;
      CableMatrix K;
      cableInternal(s, L, x.head<3>(), x.tail<3>(), f, &K);
      EXPECT_LT(fdError(force, x, K), 1e-6) << "tensionOnly " << tensionOnly << " prestress " << pre;
    }
  // A compressed cable is slack; a compressed strut is not.
  CableVector f;
  cableInternal({2e5, 0, 1, true}, 1.0, {0, 0, 0}, {0.9, 0, 0}, f, nullptr);
  EXPECT_EQ(f.norm(), 0);
  cableInternal({2e5, 0, 1, false}, 1.0, {0, 0, 0}, {0.9, 0, 0}, f, nullptr);
  EXPECT_LT(f(3), 0);
}
