#include "fbv/conditions/conditions.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

#include "fbv/io/input_error.hpp"
#include "fbv/linalg/symmetric_eigen_bounds.hpp"

namespace fbv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Truth decide(const Interval& margin) {
  if (margin.lower() > 0.0) return Truth::kHolds;
  if (margin.upper() <= 0.0) return Truth::kViolated;
  return Truth::kUndecided;
}

Interval enclosure(const CertifiedConstant& c) { return Interval(c.lower, c.upper); }

Interval smallest_eigenvalue(const IntervalMatrixX& m) {
  const EigenvalueBounds b = symmetric_eigenvalue_bounds(symmetric_part(m), 30);
  return Interval::raw(b.min_lower, b.min_upper);
}

ConditionResult make(ConditionId id, std::string statement, const Interval& value, const Interval& threshold,
                     std::vector<ConstantId> uses) {
  ConditionResult r;
  r.id = id;
  r.statement = std::move(statement);
  r.uses = std::move(uses);
  r.value = value;
  r.threshold = threshold;
  r.margin = value - threshold;
  r.truth = decide(r.margin);
  return r;
}

// K - k restricted to where (49) and (50) are defined (K > k); [0, ...] when it may be <= 0.
Interval positive_part(const Interval& x) { return Interval::raw(std::fmax(x.lower(), 0.0), std::fmax(x.upper(), 0.0)); }

}  // namespace

const char* to_string(ConditionId id) {
  switch (id) {
    case ConditionId::k45: return "45";
    case ConditionId::k46: return "46";
    case ConditionId::k46Printed: return "46-printed";
    case ConditionId::k47: return "47";
    case ConditionId::k48: return "48";
    case ConditionId::k49: return "49";
    case ConditionId::k50: return "50";
  }
  return "?";
}

bool uses_k_x(ConditionId id) { return id == ConditionId::k48 || id == ConditionId::k49 || id == ConditionId::k50; }

const char* to_string(Truth t) {
  switch (t) {
    case Truth::kHolds: return "holds";
    case Truth::kViolated: return "violated";
    case Truth::kUndecided: return "undecided";
  }
  return "?";
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kCertified: return "certified";
    case Verdict::kNotCertified: return "not_certified";
    case Verdict::kInconclusive: return "inconclusive";
  }
  return "?";
}

const std::vector<ConstantId>& constants_the_conditions_use() {
  using enum ConstantId;
  static const std::vector<ConstantId> ids{kLambdaMaxH, kKg, kKK, kKx, kMinLambdaMinKs, kMinLambdaMinBs, kMaxSkewKs, kMaxSkewBs};
  return ids;
}

void require_suspension(const RobotModel& robot) {
  if (robot.n_passive == 0)
    throw InputError({robot.model_file.string()},
                     "the model has no passive coordinates: conditions (48)-(50) need a suspension");
}

ConditionConstants condition_constants(const ConstantsReport& report) {
  RoundingScope rounding;
  ConditionConstants c;
  using enum ConstantId;
  for (const ConstantId id : constants_the_conditions_use()) {
    const CertifiedConstant& k = report.get(id);
    if (!k.valid) {
      c.complete = false;
      c.missing += std::string(c.missing.empty() ? "" : ", ") + to_string(id);
    }
  }
  c.lambda_max_H = enclosure(report.get(kLambdaMaxH));
  c.k_g = enclosure(report.get(kKg));
  c.k_K = enclosure(report.get(kKK));
  c.k_x = enclosure(report.get(kKx));
  c.skew_K = enclosure(report.get(kMaxSkewKs));
  c.skew_B = enclosure(report.get(kMaxSkewBs));
  // An infimum over ||x_p|| <= k_x: its witness bounds the exact value from above only if it
  // lies in the smallest ball k_x can give, ||x_p|| <= k_x.lower.
  for (const ConstantId id : {kMinLambdaMinKs, kMinLambdaMinBs}) {
    const CertifiedConstant& k = report.get(id);
    Interval norm_sq(0.0);
    for (const auto& [coordinate, v] : k.witness) norm_sq += sqr(Interval(v));
    const bool inside = certainly_le(norm_sq, sqr(Interval(c.k_x.lower())));
    const Interval e = Interval(k.lower, inside ? k.upper : kInf);
    (id == kMinLambdaMinKs ? c.K_min : c.B_min) = e;
  }
  return c;
}

namespace {

// (48)'s advice follows from where the stiffness K = min lambda_min(K_s) runs out. Below k_g,
// no alpha and no passive domain help: the arm's gravity gradient alone outweighs the
// suspension. Below alpha^2 lambda_max_H + k_g, no passive domain helps at this alpha: alpha
// must come down first. Above it, the coupling k_K k_x of the passive domain takes the rest.
std::string advice_for_48(const ConditionConstants& c, const Interval& alpha, const Interval& k) {
  const Interval& lam = c.lambda_max_H;
  if (c.K_min.upper() <= c.k_g.lower())
    return fmt::format("the suspension is too soft for this arm's gravity gradient: min lambda_min(K_s) <= {:.6g} <= k_g "
                       "(>= {:.6g}), so (48) fails for every alpha and every passive domain; only a stiffer suspension "
                       "or a smaller k_g (a lighter arm, narrower joint ranges) can change that",
                       c.K_min.upper(), c.k_g.lower());
  const Interval room = c.K_min - k;
  const std::string lower_alpha =
      room.lower() > 0.0 ? fmt::format("lower alpha below {:.6g} (sqrt((min lambda_min(K_s) - k_g - k_K k_x) / lambda_max_H))",
                                       sqrt(room / lam).lower())
                         : "";
  const Interval need = sqr(alpha) * lam + c.k_g;
  if (c.K_min.upper() <= need.lower())
    return fmt::format("at alpha = {:.6g}, (48) fails whatever the passive domain: min lambda_min(K_s) <= {:.6g} <= "
                       "{:.6g} = alpha^2 lambda_max_H + k_g; {}",
                       alpha.upper(), c.K_min.upper(), need.lower(),
                       lower_alpha.empty() ? fmt::format("alpha must fall below {:.6g} (sqrt((min lambda_min(K_s) - k_g) / "
                                                         "lambda_max_H)) and the passive domain shrink",
                                                         sqrt((c.K_min - c.k_g) / lam).lower())
                                           : lower_alpha);
  if (c.K_min.lower() > need.upper())
    return fmt::format("the passive domain's coupling k_K k_x (>= {:.6g}) takes the stiffness left at this alpha (<= {:.6g}): "
                       "shrink the passive domain (a smaller k_x, and with it k_K){}",
                       (c.k_K * c.k_x).lower(), (c.K_min - need).upper(), lower_alpha.empty() ? "" : ", or " + lower_alpha);
  return "a property of the suspension and alpha: lower alpha, or shrink the passive domain (smaller k_K, k_x)";
}

}  // namespace

AlphaRange alpha_range(const ConditionConstants& c) {
  RoundingScope rounding;
  AlphaRange r;
  const Interval k = c.k();
  const Interval d = positive_part(c.K_min - k);
  const Interval a = sqrt(d / c.lambda_max_H);
  // (50) solves (49) for alpha with a fixed coupling; the skew damping term grows with alpha,
  // so it is taken at the ceiling a: the range shrinks, and every alpha in it satisfies (49).
  const Interval coupling = sqr(c.coupling(Interval(a.upper())));
  const Interval b = coupling / (Interval(4.0) * c.lambda_max_H * d);
  const Interval cc = c.B_min / c.lambda_max_H;
  const Interval disc = sqr(cc) - Interval(4.0) * b;
  const Interval root = sqrt(positive_part(disc));
  r.lower = (cc - root) / Interval(2.0);
  r.upper = min(a, (cc + root) / Interval(2.0));
  r.stiffness_room = c.K_min - k;
  r.discriminant = disc;
  r.exists = r.stiffness_room.lower() > 0.0 && disc.lower() > 0.0 && certainly_lt(r.lower, r.upper);
  return r;
}

std::vector<ConditionResult> evaluate_conditions(const ConditionConstants& c, const Gains& g, const Interval& alpha) {
  RoundingScope rounding;
  std::vector<ConditionResult> out;
  const Interval lam = c.lambda_max_H;
  const Interval kp = smallest_eigenvalue(g.K_P), ki = smallest_eigenvalue(g.K_I), kd = smallest_eigenvalue(g.K_D);

  ConditionResult c45 = make(ConditionId::k45, "K_P, K_I, K_D positive definite (lambda_min > 0)", min(min(kp, ki), kd), Interval(0.0), {});
  c45.advice = "every gain matrix must be symmetric positive definite, K_I included";
  if (!g.integral_off.empty())
    c45.advice = fmt::format("the controller clamps the integral term of {} to 0 (no `i_clamp`): it runs a PD, which (45) "
                             "excludes; set `i_clamp` to the largest integral torque allowed, or pass --assume-integral for "
                             "the verdict on the PID that `i:` describes",
                             fmt::join(g.integral_off, ", "));
  out.push_back(c45);

  const IntervalMatrixX reduced = g.K_P - g.K_I / alpha;
  ConditionResult c46 = make(ConditionId::k46, "lambda_min(K_P - K_I/alpha) > alpha^2 lambda_max(H) + k_g", smallest_eigenvalue(reduced),
                             sqr(alpha) * lam + c.k_g, {ConstantId::kLambdaMaxH, ConstantId::kKg});
  c46.advice = fmt::format("raise lambda_min(K_P - K_I/alpha) above {:.6g} (for K_P = p*I, K_I = i*I: p > {:.6g} + i/alpha)",
                           c46.threshold.upper(), c46.threshold.upper());
  out.push_back(c46);

  ConditionResult printed = make(ConditionId::k46Printed, "lambda_min(K_P) > alpha^2 lambda_max(H) + lambda_min(K_I)/alpha + k_g "
                                               "(as printed; valid only for K_I a multiple of I)",
                                 kp, sqr(alpha) * lam + ki / alpha + c.k_g, {ConstantId::kLambdaMaxH, ConstantId::kKg});
  printed.decides = false;
  out.push_back(printed);

  ConditionResult c47 = make(ConditionId::k47, "lambda_min(K_D) > alpha lambda_max(H)", kd, alpha * lam, {ConstantId::kLambdaMaxH});
  c47.advice = fmt::format("raise lambda_min(K_D) above {:.6g}", c47.threshold.upper());
  out.push_back(c47);

  const Interval k = c.k();
  using enum ConstantId;
  const std::vector<ConstantId> suspension_uses = {kMinLambdaMinKs, kLambdaMaxH, kKg, kKK, kKx};
  ConditionResult c48 = make(ConditionId::k48, "min_{||x_p||<=k_x} lambda_min(K_s) > alpha^2 lambda_max(H) + k_g + k_K k_x", c.K_min,
                             sqr(alpha) * lam + k, suspension_uses);
  c48.advice = advice_for_48(c, alpha, k);
  out.push_back(c48);

  const Interval d = positive_part(c.K_min - k);
  ConditionResult c49 = make(ConditionId::k49, "min lambda_min(B_s) > alpha lambda_max(H) + (k_K k_x + skew)^2 / (4 alpha (K - k))", c.B_min,
                             alpha * lam + sqr(c.coupling(alpha)) / (Interval(4.0) * alpha * d), suspension_uses);
  for (const ConstantId id : {kMinLambdaMinBs, kMaxSkewKs, kMaxSkewBs}) c49.uses.push_back(id);
  c49.advice = "a property of the suspension and alpha: choose alpha inside (50), or shrink the passive domain";
  out.push_back(c49);

  const AlphaRange range = alpha_range(c);
  ConditionResult c50;
  c50.id = ConditionId::k50;
  c50.statement = "alpha inside the range (50)";
  c50.uses = c49.uses;
  c50.value = alpha;
  c50.threshold = hull(range.lower, range.upper);
  c50.margin = min(alpha - range.lower, range.upper - alpha);
  c50.truth = decide(c50.margin);
  if (!range.exists && c50.truth == Truth::kHolds) c50.truth = Truth::kUndecided;
  c50.advice = range.exists ? fmt::format("choose alpha in ({:.6g}, {:.6g})", range.lower.upper(), range.upper.lower())
                            : "no alpha is proven to exist for these constants: the suspension is too soft or the "
                              "coupling k_K k_x too large on this passive domain";
  out.push_back(c50);

  if (!c.complete)
    for (auto& r : out)
      if (uses_k_x(r.id) && r.truth == Truth::kHolds) {
        r.truth = Truth::kUndecided;
        r.advice = "not proven: " + c.missing + " could not be certified";
      }
  return out;
}

Verdict verdict_of(const std::vector<ConditionResult>& conditions) {
  bool undecided = false;
  for (const auto& r : conditions) {
    if (!r.decides) continue;
    if (r.truth == Truth::kViolated) return Verdict::kNotCertified;
    undecided = undecided || r.truth == Truth::kUndecided;
  }
  return undecided ? Verdict::kInconclusive : Verdict::kCertified;
}

namespace {

// The point of a grid that maximises the smallest relative margin of the conditions `counts`
// selects. The grid lies inside the proven range (50) when there is one: where the gains fail a
// condition by the same amount at every alpha (a PD's (45)), the best score ties over a stretch
// reaching below the range's lower end, and an alpha there would add a violation of (50) that
// the gains do not have (a PD file got 0.0133 outside (0.0156, 3.10)). With no proven range,
// the grid is over (0, a] (a of (51), the ceiling of (50)).
template <class Counts>
std::optional<double> best_alpha(const ConditionConstants& c, const Gains& g, Counts counts) {
  double floor = 0.0, ceiling;
  {
    RoundingScope rounding;
    const AlphaRange range = alpha_range(c);
    const Interval a = sqrt(positive_part(c.K_min - c.k()) / c.lambda_max_H);
    ceiling = std::isfinite(a.upper()) && a.upper() > 0 ? a.upper() : 10.0;
    if (range.exists) floor = range.lower.upper(), ceiling = range.upper.lower();
  }
  std::optional<double> best;
  double best_score = -kInf;
  constexpr int kSteps = 400;
  for (int s = 1; s < kSteps; ++s) {
    const double alpha = floor + (ceiling - floor) * s / kSteps;
    if (!(alpha > floor && alpha < ceiling)) continue;  // a range narrower than the rounding

    double score = kInf;
    for (const auto& r : evaluate_conditions(c, g, Interval(alpha))) {
      if (!counts(r)) continue;
      const double scale = std::fmax(std::fabs(r.threshold.upper()), 1e-300);
      score = std::fmin(score, r.margin.lower() / scale);
    }
    if (score > best_score) best_score = score, best = alpha;
  }
  return best;
}

}  // namespace

std::optional<double> choose_alpha(const ConditionConstants& c, const Gains& g) {
  return best_alpha(c, g, [](const ConditionResult& r) { return r.decides; });
}

std::optional<double> choose_suspension_alpha(const ConditionConstants& c) {
  Gains unit;  // (48)-(50) do not read the gains; any valid ones will do
  {
    RoundingScope rounding;
    unit.K_P = unit.K_I = unit.K_D = IntervalMatrixX::Identity(1, 1);
  }
  return best_alpha(c, unit, [](const ConditionResult& r) { return uses_k_x(r.id); });
}

AlphaOfGains alpha_of_gains(const ConditionConstants& c, const Gains& gains) {
  if (gains.alpha) return {gains.alpha->midpoint(), *gains.alpha, false};
  const double alpha = choose_alpha(c, gains).value_or(1.0);
  return {alpha, Interval(alpha), true};
}

}  // namespace fbv
