// Runs the structural validations (quick versions) and asserts every check.
#include "membrane/validation/structural.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace velarium;

namespace {

void expectAll(const std::vector<io::CheckResult>& checks) {
  ASSERT_FALSE(checks.empty());
  for (const auto& c : checks) {
    std::printf("%-10s %-44s value %.6g  reference %.6g  error %.3g (tolerance %.3g)\n", c.name.c_str(),
                c.quantity.c_str(), c.value, c.reference, c.error, c.tolerance);
    EXPECT_TRUE(c.pass) << c.quantity << ": " << c.value << " vs " << c.reference;
  }
}

}  // namespace

TEST(Validation, Hencky) { expectAll(membrane::henckyMembrane({})); }
TEST(Validation, Catenary) { expectAll(membrane::cableCatenary({})); }
TEST(Validation, CableFrequency) { expectAll(membrane::cableFrequency({})); }
TEST(Validation, GeneralizedAlpha) { expectAll(membrane::generalizedAlphaOscillator({})); }
