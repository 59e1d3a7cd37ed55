#include "fbv/conditions/conditions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "conditions/example_constants.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv {
namespace {

using test::point_constants;

Gains scalar_gains(double p, double i, double d, int n = 3) {
  RoundingScope rounding;
  Gains g;
  g.format = "fbverify";
  g.K_P = IntervalMatrixX::Identity(n, n) * Interval(p);
  g.K_I = IntervalMatrixX::Identity(n, n) * Interval(i);
  g.K_D = IntervalMatrixX::Identity(n, n) * Interval(d);
  return g;
}

const ConditionResult& find(const std::vector<ConditionResult>& rs, ConditionId id) {
  for (const auto& r : rs)
    if (r.id == id) return r;
  throw std::out_of_range(to_string(id));
}

TEST(Conditions, AlphaRangeMatchesHandComputation) {
  const ConditionConstants c = point_constants();
  const double k = 13.0 + 250.0 * 0.07;            // 30.5
  const double a = std::sqrt((128.0 - k) / 26.0);   // (51)
  const double b = std::pow(250.0 * 0.07, 2) / (4 * 26.0 * (128.0 - k));  // (52) without the stray alpha
  const double cc = 40.0 / 26.0;                    // (53)
  const double lo = (cc - std::sqrt(cc * cc - 4 * b)) / 2, hi = std::min(a, (cc + std::sqrt(cc * cc - 4 * b)) / 2);
  const AlphaRange r = alpha_range(c);
  ASSERT_TRUE(r.exists);
  EXPECT_TRUE(r.lower.contains(lo)) << to_string(r.lower) << " vs " << lo;
  EXPECT_TRUE(r.upper.contains(hi)) << to_string(r.upper) << " vs " << hi;
  EXPECT_LT(r.lower.width(), 1e-12);
}

// A non-symmetric suspension adds ||alpha B_skew - K_skew|| to the coupling k_K k_x of (49):
// the threshold rises by exactly that, and the range (50) narrows (the skew damping taken at
// the ceiling a of (51)).
TEST(Conditions, SkewSuspensionPartsRaiseThe49ThresholdAndNarrowThe50Range) {
  ConditionConstants skewed = point_constants();
  skewed.skew_K = Interval(3.0);
  skewed.skew_B = Interval(2.0);
  const Interval alpha(0.5);
  const auto plain = evaluate_conditions(point_constants(), scalar_gains(200, 10, 30), alpha);
  const auto with_skew = evaluate_conditions(skewed, scalar_gains(200, 10, 30), alpha);
  const double k = 13.0 + 250.0 * 0.07, kkx = 250.0 * 0.07;
  const double expected = 0.5 * 26.0 + std::pow(kkx + 3.0 + 0.5 * 2.0, 2) / (4 * 0.5 * (128.0 - k));
  EXPECT_TRUE(find(with_skew, ConditionId::k49).threshold.contains(expected)) << to_string(find(with_skew, ConditionId::k49).threshold);
  EXPECT_GT(find(with_skew, ConditionId::k49).threshold.lower(), find(plain, ConditionId::k49).threshold.upper());
  const AlphaRange r0 = alpha_range(point_constants()), r1 = alpha_range(skewed);
  ASSERT_TRUE(r0.exists && r1.exists);
  EXPECT_GT(r1.lower.lower(), r0.lower.upper());
  EXPECT_LT(r1.upper.upper(), r0.upper.lower() + 1e-12);
  // Every alpha the narrowed range admits satisfies (49) with its own (smaller) skew coupling.
  for (double t : {0.01, 0.5, 0.99}) {
    const double a = r1.lower.upper() + t * (r1.upper.lower() - r1.lower.upper());
    EXPECT_EQ(find(evaluate_conditions(skewed, scalar_gains(200, 10, 30), Interval(a)), ConditionId::k49).truth, Truth::kHolds) << a;
  }
}

TEST(Conditions, AlphaRangeIsEmptyWhenTheSuspensionIsTooSoft) {
  ConditionConstants c = point_constants();
  c.B_min = Interval(1.0);  // c^2 < 4b
  EXPECT_FALSE(alpha_range(c).exists);
  const auto rs = evaluate_conditions(c, scalar_gains(85, 25, 16), Interval(0.5));
  EXPECT_EQ(find(rs, ConditionId::k49).truth, Truth::kViolated);
  EXPECT_EQ(find(rs, ConditionId::k50).truth, Truth::kViolated);
  EXPECT_EQ(verdict_of(rs), Verdict::kNotCertified);
}

// (48)'s advice, one test per branch. Point constants: lambda_max_H = 26, k_g = 13,
// k_K k_x = 17.5. Whatever the branch, a violated (48) never asks for a larger budget or wider
// ranges: neither can help a condition that is violated for sure.
std::string advice_48(double k_min, double alpha) {
  ConditionConstants c = point_constants();
  c.K_min = Interval(k_min);
  const auto rs = evaluate_conditions(c, scalar_gains(400, 1, 100), Interval(alpha));
  EXPECT_EQ(find(rs, ConditionId::k48).truth, Truth::kViolated);
  EXPECT_EQ(verdict_of(rs), Verdict::kNotCertified);
  const std::string advice = find(rs, ConditionId::k48).advice;
  EXPECT_EQ(advice.find("budget"), std::string::npos) << advice;
  EXPECT_EQ(advice.find("widen"), std::string::npos) << advice;
  return advice;
}

TEST(Conditions, Advice48BelowTheGravityGradientBlamesTheSuspensionWhateverAlphaAndDomain) {
  const std::string a = advice_48(12, 0.5);  // K = 12 <= k_g = 13
  EXPECT_NE(a.find("too soft for this arm's gravity gradient"), std::string::npos) << a;
  EXPECT_NE(a.find("every alpha and every passive domain"), std::string::npos) << a;
  EXPECT_EQ(a.find("lower alpha"), std::string::npos) << a;
}

TEST(Conditions, Advice48BelowAlphaTermAndGravityGradientAsksForASmallerAlphaFirst) {
  // alpha = 2: alpha^2 lambda + k_g = 117 >= K = 110; K - k_g - k_K k_x = 79.5 > 0.
  const std::string a = advice_48(110, 2);
  EXPECT_NE(a.find("fails whatever the passive domain"), std::string::npos) << a;
  EXPECT_NE(a.find("lower alpha below 1.7486"), std::string::npos) << a;  // sqrt(79.5 / 26)
  // K = 25 at alpha = 0.7: 25.74 >= 25, and K - k_g - k_K k_x < 0: both must change.
  const std::string both = advice_48(25, 0.7);
  EXPECT_NE(both.find("alpha must fall below 0.67936"), std::string::npos) << both;  // sqrt(12 / 26)
  EXPECT_NE(both.find("the passive domain shrink"), std::string::npos) << both;
}

TEST(Conditions, Advice48AboveAlphaTermAndGravityGradientBlamesThePassiveDomainsCoupling) {
  // alpha = 0.5: alpha^2 lambda + k_g = 19.5 < K = 25 < 19.5 + 17.5; K - k_g - k_K k_x < 0.
  const std::string a = advice_48(25, 0.5);
  EXPECT_NE(a.find("coupling k_K k_x (>= 17.5) takes the stiffness left at this alpha (<= 5.5)"), std::string::npos) << a;
  EXPECT_NE(a.find("shrink the passive domain"), std::string::npos) << a;
  EXPECT_EQ(a.find("lower alpha"), std::string::npos) << a;
  // K = 35: 4.5 left above k_g + k_K k_x, so a smaller alpha is the other way out.
  const std::string either = advice_48(35, 0.5);
  EXPECT_NE(either.find("or lower alpha below 0.41602"), std::string::npos) << either;  // sqrt(4.5 / 26)
}

TEST(Conditions, Advice48WhenTheEnclosuresStraddleTheBranchesNamesBothRemedies) {
  ConditionConstants c = point_constants();
  c.K_min = Interval(19.0, 20.0);  // straddles alpha^2 lambda + k_g = 19.5
  const auto rs = evaluate_conditions(c, scalar_gains(400, 1, 100), Interval(0.5));
  EXPECT_EQ(find(rs, ConditionId::k48).truth, Truth::kViolated);
  EXPECT_EQ(find(rs, ConditionId::k48).advice, "a property of the suspension and alpha: lower alpha, or shrink the passive domain (smaller k_K, k_x)");
}

// Condition (46): lambda_min(K_P - K_I/alpha) > alpha^2 lambda + k_g = 6.5 + 13 = 19.5 at alpha = 0.5.
TEST(Conditions, GainJustAboveOrBelowThe46ThresholdFlipsIt) {
  const ConditionConstants c = point_constants();
  const double threshold = 0.25 * 26.0 + 13.0 + 25.0 / 0.5;  // K_P threshold for K_I = 25
  EXPECT_EQ(find(evaluate_conditions(c, scalar_gains(threshold + 1e-9, 25, 16), Interval(0.5)), ConditionId::k46).truth, Truth::kHolds);
  EXPECT_EQ(find(evaluate_conditions(c, scalar_gains(threshold - 1e-9, 25, 16), Interval(0.5)), ConditionId::k46).truth, Truth::kViolated);
}

TEST(Conditions, GainJustAboveOrBelowThe47ThresholdFlipsIt) {
  const ConditionConstants c = point_constants();
  EXPECT_EQ(find(evaluate_conditions(c, scalar_gains(85, 25, 13.0 + 1e-9), Interval(0.5)), ConditionId::k47).truth, Truth::kHolds);
  EXPECT_EQ(find(evaluate_conditions(c, scalar_gains(85, 25, 13.0 - 1e-9), Interval(0.5)), ConditionId::k47).truth, Truth::kViolated);
}

TEST(Conditions, WideEnclosuresLeaveConditionsUndecidedNeverHolding) {
  ConditionConstants c = point_constants();
  c.k_g = Interval(5.0, 40.0);  // the truth could be on either side of the (46) threshold
  const auto rs = evaluate_conditions(c, scalar_gains(0.25 * 26 + 20 + 50, 25, 16), Interval(0.5));
  EXPECT_EQ(find(rs, ConditionId::k46).truth, Truth::kUndecided);
  EXPECT_EQ(verdict_of(rs), Verdict::kInconclusive);
}

TEST(Conditions, NonPositiveDefiniteIntegralGainViolates45) {
  const auto rs = evaluate_conditions(point_constants(), scalar_gains(85, 0, 16), Interval(0.5));
  EXPECT_EQ(find(rs, ConditionId::k45).truth, Truth::kViolated);
}

// A ROS file without `i_clamp` runs a PD: the verdict is not certified under (45), and the
// advice names the clamp (not "certified" with a warning underneath).
TEST(Conditions, ClampedIntegralIsNotCertifiedUnder45WithTheClampAsReason) {
  Gains pd = scalar_gains(85, 0, 16);
  pd.integral_off = {"Joint_1", "Joint_2", "Joint_3"};
  const auto rs = evaluate_conditions(point_constants(), pd, Interval(0.5));
  EXPECT_EQ(find(rs, ConditionId::k45).truth, Truth::kViolated);
  EXPECT_EQ(verdict_of(rs), Verdict::kNotCertified);
  EXPECT_NE(find(rs, ConditionId::k45).advice.find("clamps the integral term of Joint_1, Joint_2, Joint_3 to 0"), std::string::npos)
      << find(rs, ConditionId::k45).advice;
  EXPECT_NE(find(rs, ConditionId::k45).advice.find("--assume-integral"), std::string::npos);
}

TEST(Conditions, PrintedForm46IsReportedButDoesNotDecide) {
  const auto rs = evaluate_conditions(point_constants(), scalar_gains(85, 25, 16), Interval(0.5));
  EXPECT_FALSE(find(rs, ConditionId::k46Printed).decides);
  EXPECT_EQ(verdict_of(rs), Verdict::kCertified);
}

TEST(Conditions, UnprovenKxMakesSuspensionConditionsUndecided) {
  ConditionConstants c = point_constants();
  c.complete = false;
  c.missing = "k_x";
  const auto rs = evaluate_conditions(c, scalar_gains(85, 25, 16), Interval(0.5));
  EXPECT_EQ(find(rs, ConditionId::k48).truth, Truth::kUndecided);
  EXPECT_EQ(verdict_of(rs), Verdict::kInconclusive);
}

TEST(Conditions, ChosenAlphaCertifiesWhenOneExists) {
  const ConditionConstants c = point_constants();
  const Gains g = scalar_gains(120, 25, 40);
  const auto alpha = choose_alpha(c, g);
  ASSERT_TRUE(alpha);
  EXPECT_EQ(verdict_of(evaluate_conditions(c, g, Interval(*alpha))), Verdict::kCertified);
}

// Gains that fail a condition at every alpha (a PD's (45), gains far too weak for (46), (47))
// tie the best score over a stretch that may leave (50): the chosen alpha stays inside the proven
// range, so the report does not add a violation of (50) that the gains do not have.
TEST(Conditions, ChosenAlphaLiesInsideTheProvenRange) {
  const ConditionConstants c = point_constants();
  const AlphaRange range = alpha_range(c);
  ASSERT_TRUE(range.exists);
  Gains pd = scalar_gains(85, 0, 16);
  pd.integral_off = {"Joint_1", "Joint_2", "Joint_3"};
  for (const Gains& g : {pd, scalar_gains(85, 0, 16), scalar_gains(1, 1, 1), scalar_gains(1e4, 1e-3, 0.5),
                         scalar_gains(120, 25, 40)}) {
    const AlphaOfGains alpha = alpha_of_gains(c, g);
    EXPECT_TRUE(alpha.chosen);
    EXPECT_GT(alpha.alpha, range.lower.upper()) << alpha.alpha;
    EXPECT_LT(alpha.alpha, range.upper.lower()) << alpha.alpha;
    EXPECT_EQ(find(evaluate_conditions(c, g, alpha.enclosure), ConditionId::k50).truth, Truth::kHolds) << alpha.alpha;
  }
  const auto suspension_alpha = choose_suspension_alpha(c);
  ASSERT_TRUE(suspension_alpha);
  EXPECT_GT(*suspension_alpha, range.lower.upper());
  EXPECT_LT(*suspension_alpha, range.upper.lower());
}

TEST(Conditions, AModelWithoutSuspensionIsBadInputNamingItsFile) {
  RobotModel arm;
  arm.model_file = "models/fixed-arm.yaml";
  arm.n_passive = 0;
  try {
    require_suspension(arm);
    FAIL() << "a model without passive coordinates was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("models/fixed-arm.yaml"), std::string::npos) << e.what();
  }
  arm.n_passive = 1;
  EXPECT_NO_THROW(require_suspension(arm));
}

}  // namespace
}  // namespace fbv
