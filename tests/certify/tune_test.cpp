#include "fbv/certify/tune.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "conditions/example_constants.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv {
namespace {

using test::enclosed_constants;
using test::point_constants;

Gains scalar_gains(const Interval& p, const Interval& i, const Interval& d) {
  RoundingScope rounding;
  Gains g;
  g.format = "fbverify";
  g.K_P = IntervalMatrixX::Identity(3, 3) * p;
  g.K_I = IntervalMatrixX::Identity(3, 3) * i;
  g.K_D = IntervalMatrixX::Identity(3, 3) * d;
  return g;
}

Gains suggested_gains(const Tuning& t) { return scalar_gains(t.K_P.value, t.k_I.value, t.K_D.value); }

Truth truth_of(const std::vector<ConditionResult>& rs, ConditionId id) {
  for (const auto& r : rs)
    if (r.id == id) return r.truth;
  throw std::out_of_range(to_string(id));
}

TEST(Decimals, AtLeastIsTheSmallestThreeDigitDecimalAbove) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-4, 5);
  for (int n = 0; n < 2000; ++n) {
    const double x = std::pow(10.0, exponent(rng));
    const Decimal d = decimal_at_least(x);
    EXPECT_GE(d.value.lower(), x) << d.text;
    EXPECT_LE(d.value.lower(), x * (1 + 1e-2)) << d.text;  // one unit in the third digit, at most
    EXPECT_EQ(d.value, Interval::from_decimal(d.text));
    EXPECT_EQ(d.text.find('e'), std::string::npos) << "plain notation: " << d.text;
    std::string digits;
    for (char ch : d.text)
      if (std::isdigit(static_cast<unsigned char>(ch))) digits += ch;
    EXPECT_LE(digits.substr(digits.find_first_not_of('0')).find_last_not_of('0') + 1, 3u) << d.text;
  }
  EXPECT_EQ(decimal_at_least(161.3).text, "162");
  // The double 0.05 lies above the real 0.05, so the enclosure of "0.0500" starts below it.
  EXPECT_EQ(decimal_at_least(0.05).text, "0.0501");
  EXPECT_EQ(nearest_decimal(0.8).text, "0.800");
}

// The bounds tune reports are the thresholds of (46) and (47): gains a little above hold, a
// little below are violated (point constants) or at best undecided (enclosures), at every alpha
// of the range and every k_I.
TEST(Tune, BoundsFlipTheConditions46And47) {
  std::mt19937_64 rng(7);
  for (const ConditionConstants& c : {point_constants(), enclosed_constants()}) {
    const bool exact = c.k_g.width() == 0;
    const AlphaRange range = alpha_range(c);
    ASSERT_TRUE(range.exists);
    std::uniform_real_distribution<double> alpha_in(range.lower.upper(), range.upper.lower()), k_I_in(0.1, 200);
    for (int n = 0; n < 300; ++n) {
      const Interval alpha(alpha_in(rng)), k_I(k_I_in(rng));
      const GainBounds b = gain_bounds(c, alpha, k_I);
      const double eps = 1e-9;
      const auto above = evaluate_conditions(
          c, scalar_gains(Interval(b.K_P.upper() * (1 + eps)), k_I, Interval(b.K_D.upper() * (1 + eps))), alpha);
      EXPECT_EQ(truth_of(above, ConditionId::k46), Truth::kHolds);
      EXPECT_EQ(truth_of(above, ConditionId::k47), Truth::kHolds);
      const auto below = evaluate_conditions(
          c, scalar_gains(Interval(b.K_P.upper() * (1 - eps)), k_I, Interval(b.K_D.upper() * (1 - eps))), alpha);
      for (ConditionId id : {ConditionId::k46, ConditionId::k47}) {
        EXPECT_NE(truth_of(below, id), Truth::kHolds) << to_string(id);
        if (exact) { EXPECT_EQ(truth_of(below, id), Truth::kViolated) << to_string(id); }
      }
    }
  }
}

TEST(Tune, SuggestedGainsCertifyForEveryMarginAndChoice) {
  for (const ConditionConstants& c : {point_constants(), enclosed_constants()}) {
    for (double margin : {1e-3, 0.1, 1.0}) {
      for (const TuneRequest& request : {TuneRequest{{}, {}, margin}, TuneRequest{0.5, 25.0, margin}}) {
        const Tuning t = tune(c, request);
        ASSERT_EQ(t.status, AlphaRangeStatus::kProven);
        EXPECT_EQ(t.alpha_chosen, !request.alpha);
        EXPECT_EQ(t.k_I_chosen, !request.k_I);
        EXPECT_GE(t.K_P.value.lower(), t.bounds.K_P.upper() * (1 + margin));
        EXPECT_GE(t.K_D.value.lower(), t.bounds.K_D.upper() * (1 + margin));
        const auto rs = evaluate_conditions(c, suggested_gains(t), t.alpha.value);
        EXPECT_EQ(verdict_of(rs), Verdict::kCertified) << "margin " << margin << " alpha " << t.alpha.text;
      }
    }
  }
}

TEST(Tune, ChosenAlphaIsAReadableDecimalInsideTheRange) {
  const ConditionConstants c = enclosed_constants();
  const Tuning t = tune(c, {});
  EXPECT_GT(t.alpha.value.lower(), t.range.lower.upper());
  EXPECT_LT(t.alpha.value.upper(), t.range.upper.lower());
  EXPECT_LE(t.alpha.text.size(), 5u) << t.alpha.text;  // "0.xyz"
  // The default K_I: the integral term k_I/alpha equals alpha^2 lambda + k_g (upper sides).
  RoundingScope rounding;
  const double rest = (sqr(t.alpha.value) * c.lambda_max_H + c.k_g).upper();
  EXPECT_NEAR(t.k_I.value.lower() / t.alpha.value.midpoint(), rest, rest * 1e-2);
}

TEST(Tune, EmptyRangeSaysWhichPartOf50Fails) {
  ConditionConstants soft = point_constants();
  soft.B_min = Interval(1.0);  // c^2 < 4b
  Tuning t = tune(soft, {});
  EXPECT_EQ(t.status, AlphaRangeStatus::kEmpty);
  EXPECT_NE(t.why.find("c^2 < 4b"), std::string::npos) << t.why;

  ConditionConstants weak = point_constants();
  weak.K_min = Interval(20.0);  // K <= k = 30.5
  t = tune(weak, {});
  EXPECT_EQ(t.status, AlphaRangeStatus::kEmpty);
  EXPECT_NE(t.why.find("K <= k"), std::string::npos) << t.why;
}

TEST(Tune, StraddlingOrUnprovenConstantsLeaveTheRangeUndecided) {
  ConditionConstants wide = point_constants();
  wide.B_min = Interval(1.0, 40.0);
  EXPECT_EQ(tune(wide, {}).status, AlphaRangeStatus::kUndecided);

  ConditionConstants unproven = point_constants();
  unproven.complete = false;
  unproven.missing = "k_x";
  const Tuning t = tune(unproven, {});
  EXPECT_EQ(t.status, AlphaRangeStatus::kUndecided);
  EXPECT_NE(t.why.find("k_x"), std::string::npos);
}

// Found by the audit of issue 19 #5: --margin 1e308 made the suggested K_P infinite, and
// decimal_at_least(inf) cast inf to an integer (undefined behaviour, then a string of -2^31 zeros).
TEST(Tune, RefusesSuggestionsBeyondWhatAGainsFileMayHold) {
  const ConditionConstants c = point_constants();
  const double alpha = tune(c, {}).alpha.value.midpoint();
  // k_I/alpha alone puts K_P's bound at the cap: with the margin, above it.
  for (const TuneRequest request : {TuneRequest{{}, {}, 1e308}, TuneRequest{{}, 1e13, 0.1},
                                    TuneRequest{alpha, kMaxGainMagnitude * alpha, 0.1}}) {
    try {
      tune(c, request);
      ADD_FAILURE() << "no error for k_I " << request.k_I.value_or(0) << ", margin " << request.margin;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a gains file may hold"), std::string::npos) << e.what();
    }
  }
}

TEST(Tune, RefusesAnAlphaOutsideTheRangeAndANonPositiveKi) {
  const ConditionConstants c = point_constants();
  const AlphaRange r = alpha_range(c);
  for (double alpha : {r.lower.lower() / 2, r.upper.upper() * 1.01, r.upper.lower()})
    EXPECT_THROW(tune(c, {alpha, 25.0, 0.1}), InputError) << alpha;
  EXPECT_THROW(tune(c, {{}, 0.0, 0.1}), InputError);
  EXPECT_THROW(tune(c, {{}, -1.0, 0.1}), InputError);
}

}  // namespace
}  // namespace fbv
