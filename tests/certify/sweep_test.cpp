// The sweeps' bisection: the value it returns certifies, the value a tolerance above does not,
// and the answer is within the tolerance of the threshold (property over random thresholds).
#include <gtest/gtest.h>

#include <random>

#include "fbv/certify/sweep.hpp"

namespace fbv {
namespace {

TEST(LargestCertified, BracketsAMonotoneThreshold) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    const double lo = std::uniform_real_distribution<double>(0, 1)(rng), hi = lo + std::uniform_real_distribution<double>(0.1, 3)(rng);
    const double threshold = std::uniform_real_distribution<double>(lo - 0.5, hi + 0.5)(rng);
    const double tolerance = std::uniform_real_distribution<double>(1e-4, 0.2)(rng) * (hi - lo);
    int calls = 0;
    const SweepResult r = largest_certified(lo, hi, tolerance, [&](double x) {
      ++calls;
      return SweepStep{x, x <= threshold ? Verdict::kCertified : Verdict::kNotCertified, "", 0};
    });
    EXPECT_EQ(calls, static_cast<int>(r.steps.size()));
    if (threshold >= hi) {
      ASSERT_TRUE(r.certified);
      EXPECT_EQ(*r.certified, hi);
      EXPECT_EQ(calls, 1);
      continue;
    }
    EXPECT_GT(r.first_failing, threshold);
    EXPECT_LE(r.first_failing - lo, hi - lo);
    if (r.certified) {
      EXPECT_LE(*r.certified, threshold);
      EXPECT_LE(r.first_failing - *r.certified, tolerance);
    } else {
      EXPECT_LE(r.first_failing - lo, tolerance);  // nothing certified: the threshold is below lo + tolerance
      EXPECT_LT(threshold, lo + tolerance);
    }
  }
}

TEST(LargestCertified, InconclusiveCountsAsFailure) {
  const SweepResult r = largest_certified(0, 1, 0.3, [](double x) {
    return SweepStep{x, x < 0.4 ? Verdict::kCertified : Verdict::kInconclusive, "(46) undecided", 0};
  });
  ASSERT_TRUE(r.certified);
  EXPECT_LT(*r.certified, 0.4);
  EXPECT_GE(r.first_failing, 0.4);
}

}  // namespace
}  // namespace fbv
