// Discrete moment properties of the regularized delta functions, checked at
// many shifts r: what each kernel is built to satisfy, to round-off.
#include "ibm/kernels/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace velarium::ibm;

namespace {

struct Sums {
  double m0 = 0, m1 = 0, m2 = 0, even = 0, odd = 0, sq = 0;
};

// Sums over the integer points j of phi(r - j) for a shift r in [0, 1).
Sums sums(const Kernel& k, double r) {
  Sums s;
  for (int j = -4; j <= 4; ++j) {
    const double d = r - j, p = k(d);
    s.m0 += p;
    s.m1 += d * p;
    s.m2 += d * d * p;
    s.sq += p * p;
    (j % 2 == 0 ? s.even : s.odd) += p;
  }
  return s;
}

}  // namespace

TEST(Kernels, SupportAndSymmetry) {
  for (auto t : {KernelType::Peskin4, KernelType::Roma3, KernelType::Linear2, KernelType::Cosine4}) {
    const Kernel k(t);
    EXPECT_EQ(k(k.halfWidth()), 0.0) << toString(t);
    EXPECT_EQ(k(k.halfWidth() + 0.3), 0.0) << toString(t);
    EXPECT_GT(k(k.halfWidth() - 0.01), 0.0) << toString(t);
    for (double r = 0; r < 2.5; r += 0.01) {
      EXPECT_EQ(k(r), k(-r));
      EXPECT_GE(k(r), 0.0);
    }
    EXPECT_EQ(kernelFromString(toString(t)), t);
  }
  EXPECT_FALSE(kernelFromString("peskin"));
}

TEST(Kernels, ZerothAndFirstMoments) {
  for (auto t : {KernelType::Peskin4, KernelType::Roma3, KernelType::Linear2}) {
    const Kernel k(t);
    for (double r = 0; r < 1; r += 1.0 / 64 + 1e-4) {
      const auto s = sums(k, r);
      EXPECT_NEAR(s.m0, 1, 1e-14) << toString(t) << " r=" << r;
      EXPECT_NEAR(s.m1, 0, 1e-14) << toString(t) << " r=" << r;
    }
  }
  // Cosine: exact partition of unity, first moment only approximately.
  const Kernel c(KernelType::Cosine4);
  for (double r = 0; r < 1; r += 1.0 / 64 + 1e-4) {
    const auto s = sums(c, r);
    EXPECT_NEAR(s.m0, 1, 1e-14);
    EXPECT_LT(std::abs(s.m1), 0.03);
  }
}

TEST(Kernels, EvenOddSplitAndSquareSum) {
  for (double r = 0; r < 1; r += 1.0 / 64 + 1e-4) {
    const auto p = sums(Kernel(KernelType::Peskin4), r);
    EXPECT_NEAR(p.even, 0.5, 1e-14);
    EXPECT_NEAR(p.odd, 0.5, 1e-14);
    EXPECT_NEAR(p.sq, 3.0 / 8, 1e-14);
    const auto c = sums(Kernel(KernelType::Cosine4), r);
    EXPECT_NEAR(c.even, 0.5, 1e-14);
    const auto m = sums(Kernel(KernelType::Roma3), r);
    EXPECT_NEAR(m.sq, 0.5, 1e-14);
  }
}

TEST(Kernels, PointsCoverSupport) {
  for (auto t : {KernelType::Peskin4, KernelType::Roma3, KernelType::Linear2, KernelType::Cosine4}) {
    const Kernel k(t);
    EXPECT_EQ(k.points(), int(std::ceil(2 * k.halfWidth())));
  }
}
