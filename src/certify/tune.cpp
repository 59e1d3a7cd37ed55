#include "fbv/certify/tune.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fbv/io/input_error.hpp"

namespace fbv {

const char* to_string(AlphaRangeStatus s) {
  switch (s) {
    case AlphaRangeStatus::kProven: return "proven";
    case AlphaRangeStatus::kEmpty: return "empty";
    case AlphaRangeStatus::kUndecided: return "undecided";
  }
  return "?";
}

namespace {

// m * 10^exponent in plain notation ("161", "0.0521", "1200"), which every gains reader takes.
Decimal make_decimal(long long m, int exponent) {
  std::string digits = std::to_string(m);
  std::string text;
  if (exponent >= 0) {
    text = digits + std::string(exponent, '0');
  } else {
    const int point = static_cast<int>(digits.size()) + exponent;
    text = point > 0 ? digits.substr(0, point) + "." + digits.substr(point)
                     : "0." + std::string(-point, '0') + digits;
  }
  return {text, Interval::from_decimal(text)};
}

// x = m * 10^exponent with m of `digits` digits (before rounding m).
int exponent_for(double x, int digits) { return static_cast<int>(std::floor(std::log10(x))) - (digits - 1); }

// A number the user gave, as the gains file will carry it (the shortest text that reads back).
Decimal as_written(double x) {
  const std::string text = fmt::format("{}", x);
  return {text, Interval::from_decimal(text)};
}

// A condition of the tuning domain (48)-(50) that is certainly false, in words; empty if none.
std::string why_empty(const AlphaRange& r) {
  if (r.stiffness_room.upper() <= 0.0)
    return fmt::format("K <= k: the suspension's least stiffness min lambda_min(K_s) is at most k = k_g + k_K k_x "
                       "(K - k <= {:.6g})",
                       r.stiffness_room.upper());
  if (r.discriminant.upper() < 0.0)
    return fmt::format("c^2 < 4b: the suspension's least damping B/lambda_max(H) is too small for the coupling "
                       "k_K k_x (c^2 - 4b <= {:.6g})",
                       r.discriminant.upper());
  if (r.upper.upper() <= r.lower.lower())
    return fmt::format("the ends of (50) cross: the upper end {:.6g} is below the lower end {:.6g}", r.upper.upper(),
                       r.lower.lower());
  return "";
}

}  // namespace

Decimal nearest_decimal(double x, int digits) {
  const int e = exponent_for(x, digits);
  return make_decimal(std::llround(x / std::pow(10.0, e)), e);
}

Decimal decimal_at_least(double x, int digits) {
  int e = exponent_for(x, digits);
  auto m = static_cast<long long>(std::ceil(x / std::pow(10.0, e)));
  Decimal d = make_decimal(m, e);
  while (d.value.lower() < x) d = make_decimal(++m, e);  // the division above rounds either way
  return d;
}

GainBounds gain_bounds(const ConditionConstants& c, const Interval& alpha, const Interval& k_I) {
  RoundingScope rounding;
  Gains g;  // K_P = K_D = 0: only the thresholds are read
  g.K_P = g.K_D = IntervalMatrixX::Zero(1, 1);
  g.K_I = IntervalMatrixX::Constant(1, 1, k_I);
  GainBounds b;
  for (const auto& r : evaluate_conditions(c, g, alpha)) {
    if (r.id == ConditionId::k46) b.K_P = r.threshold + k_I / alpha;  // lambda_min(K_P - k_I/alpha I) = lambda_min(K_P) - k_I/alpha
    if (r.id == ConditionId::k47) b.K_D = r.threshold;
  }
  return b;
}

Interval default_k_I(const ConditionConstants& c, const Interval& alpha) {
  RoundingScope rounding;
  return alpha * (sqr(alpha) * c.lambda_max_H + c.k_g);
}

Tuning tune(const ConditionConstants& c, const TuneRequest& request) {
  Tuning t;
  t.range = alpha_range(c);
  t.margin = request.margin;
  if (!t.range.exists) {
    t.why = why_empty(t.range);
    t.status = t.why.empty() ? AlphaRangeStatus::kUndecided : AlphaRangeStatus::kEmpty;
    if (t.why.empty()) t.why = "the enclosures of the constants straddle the conditions of (50): tighten them (--gap, --time-limit)";
    return t;
  }
  if (!c.complete) {
    t.status = AlphaRangeStatus::kUndecided;
    t.why = "not proven: " + c.missing + " could not be certified, and (48)-(50) use it";
    return t;
  }
  t.status = AlphaRangeStatus::kProven;

  const double lo = t.range.lower.upper(), hi = t.range.upper.lower();
  if (request.alpha) {
    t.alpha = as_written(*request.alpha);
    if (!(t.alpha.value.lower() > lo && t.alpha.value.upper() < hi))
      throw InputError({"--alpha"}, fmt::format("alpha = {} is not proven inside the range (50), ({:.6g}, {:.6g}): "
                                                "choose alpha in it, or omit --alpha",
                                                *request.alpha, lo, hi));
  } else {
    // choose_suspension_alpha lies in the range; round it to a readable decimal still inside.
    const double chosen = choose_suspension_alpha(c).value_or((lo + hi) / 2);
    for (int digits = 3; digits <= 17; ++digits) {
      t.alpha = nearest_decimal(chosen, digits);
      if (t.alpha.value.lower() > lo && t.alpha.value.upper() < hi) break;
    }
    t.alpha_chosen = true;
  }

  // The suggestion is a gains file, which may hold no gain beyond kMaxGainMagnitude (a large
  // --ki or --margin, or constants of a model whose numbers are huge, would ask for one).
  const auto suggested = [&](double x, const char* what) {
    if (!(x <= kMaxGainMagnitude))
      throw InputError({request.k_I ? "--ki" : "--margin"},
                       fmt::format("the suggested {} would be {:.6g}, beyond the {:g} a gains file may hold: lower {}",
                                   what, x, kMaxGainMagnitude, request.k_I ? "--ki or --margin" : "--margin"));
    return decimal_at_least(x);
  };
  if (request.k_I) {
    if (!(*request.k_I > 0.0))
      throw InputError({"--ki"}, fmt::format("k_I = {} must be positive: (45) needs K_I positive definite", *request.k_I));
    if (*request.k_I > kMaxGainMagnitude)
      throw InputError({"--ki"}, fmt::format("k_I = {} is beyond the {:g} a gains file may hold", *request.k_I, kMaxGainMagnitude));
    t.k_I = as_written(*request.k_I);
  } else {
    t.k_I = suggested(default_k_I(c, t.alpha.value).upper(), "k_I");
    t.k_I_chosen = true;
  }

  t.bounds = gain_bounds(c, t.alpha.value, t.k_I.value);
  const auto above = [&](const Interval& bound, const char* what) {
    RoundingScope rounding;
    return suggested((bound * Interval(1.0 + request.margin)).upper(), what);
  };
  t.K_P = above(t.bounds.K_P, "K_P");
  t.K_D = above(t.bounds.K_D, "K_D");
  return t;
}

}  // namespace fbv
