// The sweeps' bisection: the value it returns certifies, the value a tolerance above does not,
// and the answer is within the tolerance of the threshold (property over random thresholds).
// The refinement of an inconclusive verdict: on box budgets (deterministic), the planar model's
// tuned gains, inconclusive on a tiny budget, are certified by refining only the constants the
// undecided conditions use; the others keep their first enclosures.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fbv/certify/sweep.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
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

TEST(CertifyGains, RefinesOnlyWhatAnInconclusiveVerdictHangsOn) {
  const RobotModel robot = load_robot_model(shipped_model("planar/model-pitch-1.4.yaml"));
  const Gains gains = load_gains(shipped_model("planar/gains-paper-tuned.yaml"), robot);
  const ConstantsOptions tiny{.time_limit_seconds = 0, .max_boxes = 40};
  const GainsVerdict first = certify_gains(robot, gains, tiny);
  ASSERT_EQ(first.verdict, Verdict::kInconclusive) << "the budget is no longer too small to decide";
  EXPECT_TRUE(first.refinements.empty());

  const GainsVerdict refined = certify_gains(robot, gains, tiny, {}, 600);
  EXPECT_EQ(refined.verdict, Verdict::kCertified);
  ASSERT_FALSE(refined.refinements.empty());
  std::vector<ConstantId> ever_refined;
  for (const auto& round : refined.refinements)
    for (const ConstantId id : round) {
      const auto& used = constants_the_conditions_use();
      EXPECT_NE(std::find(used.begin(), used.end(), id), used.end()) << to_string(id);
      ever_refined.push_back(id);
    }
  // The first round refines what the first verdict's undecided conditions use and nothing else.
  const auto& round = refined.refinements.front();
  const bool refines_k_x = std::count(round.begin(), round.end(), ConstantId::kKx) > 0;
  for (const ConstantId id : round) {
    bool used_by_an_undecided_one = refines_k_x && info_of(id).domain == ConstantDomain::kKxBall;
    for (const auto& c : first.conditions)
      if (c.decides && c.truth == Truth::kUndecided)
        used_by_an_undecided_one = used_by_an_undecided_one || std::count(c.uses.begin(), c.uses.end(), id) > 0;
    EXPECT_TRUE(used_by_an_undecided_one) << to_string(id);
  }
  for (const auto& c : first.report.constants)
    if (std::find(ever_refined.begin(), ever_refined.end(), c.id) == ever_refined.end()) {
      EXPECT_EQ(refined.report.get(c.id).lower, c.lower) << c.name();
      EXPECT_EQ(refined.report.get(c.id).upper, c.upper) << c.name();
    }
}

}  // namespace
}  // namespace fbv::test
