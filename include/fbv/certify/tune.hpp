// fbverify tune: the paper's tuning procedure (Section III) on certified constants. Conditions
// (48)-(50) do not depend on the gains: they decide whether any alpha exists (the range (50)).
// For an alpha in that range and K_I = k_I I, the gains are then bounded from below by the
// sound (46), lambda_min(K_P) > alpha^2 lambda_max(H) + k_g + k_I/alpha, and by (47),
// lambda_min(K_D) > alpha lambda_max(H). The suggestion puts K_P and K_D a safety margin above
// the conservative (upper) side of these bounds, as decimals the gains reader encloses exactly
// as tune computed with.
#pragma once

#include <optional>
#include <string>

#include "fbv/conditions/conditions.hpp"
#include "fbv/constants/constants.hpp"

namespace fbv {

// A number as written in a gains file, and the interval the gains reader encloses it in.
struct Decimal {
  std::string text;
  Interval value;
};
// The nearest decimal with `digits` significant digits.
Decimal nearest_decimal(double x, int digits = 3);
// The smallest decimal with `digits` significant digits whose enclosure lies above x (x > 0).
Decimal decimal_at_least(double x, int digits = 3);

// Enclosures of the lower bounds on lambda_min(K_P) and lambda_min(K_D) for K_I = k_I I: the
// thresholds of (46) and (47) as evaluate_conditions states them.
struct GainBounds {
  Interval K_P, K_D;
};
GainBounds gain_bounds(const ConditionConstants& c, const Interval& alpha, const Interval& k_I);

// The default K_I when the user gives none: k_I = alpha (alpha^2 lambda_max(H) + k_g), so that
// the integral term k_I/alpha takes as much of K_P's bound as the proportional part does
// (the paper picks K_I by hand; its planar Table I and rover (62) have k_I/alpha at 0.5x and
// 2.5x of the rest).
Interval default_k_I(const ConditionConstants& c, const Interval& alpha);

struct TuneRequest {
  std::optional<double> alpha, k_I;  // absent: chosen by fbverify
  double margin = 0.1;               // K_P, K_D at least (1 + margin) x their bounds
};

enum class AlphaRangeStatus { kProven, kEmpty, kUndecided };
const char* to_string(AlphaRangeStatus s);  // "proven", "empty", "undecided"

struct Tuning {
  AlphaRange range;
  AlphaRangeStatus status = AlphaRangeStatus::kUndecided;
  std::string why;  // for an empty or undecided range: which part of (50) fails, in words
  // The rest is set only when status is kProven.
  Decimal alpha, k_I, K_P, K_D;
  bool alpha_chosen = false, k_I_chosen = false;
  GainBounds bounds;
  double margin = 0;
};

// The alpha range and, when it is proven, the suggested gains. Throws InputError when a
// requested alpha is not proven inside the range (50) or a requested k_I is not positive.
Tuning tune(const ConditionConstants& c, const TuneRequest& request);

}  // namespace fbv
