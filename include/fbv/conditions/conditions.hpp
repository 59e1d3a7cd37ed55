// The paper's stability conditions (45)-(50), in the sound forms of docs/method.md,
// evaluated in interval arithmetic on certified constant enclosures. Each condition is written
// as margin = lhs - rhs > 0 and its interval decides it:
//   holds      margin.lower > 0            (for every value the constants can take)
//   violated   margin.upper <= 0           (even with the attained witness values)
//   undecided  otherwise                   (the enclosures straddle: tighten them)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fbv/problems/certified_constant.hpp"
#include "fbv/gains/gains.hpp"

namespace fbv {

enum class Truth { kHolds, kViolated, kUndecided };
const char* to_string(Truth t);

// The conditions, in the order evaluate_conditions reports them. to_string gives the paper's
// number, as every output writes it; k46Printed is (46) as printed, reported beside the sound
// form and never deciding.
enum class ConditionId { k45, k46, k46Printed, k47, k48, k49, k50 };
inline constexpr ConditionId kConditionIds[] = {ConditionId::k45, ConditionId::k46, ConditionId::k46Printed, ConditionId::k47,
                                                ConditionId::k48, ConditionId::k49, ConditionId::k50};
const char* to_string(ConditionId id);  // "45", "46", "46-printed", "47", ..., "50"
// (48)-(50): the conditions that use k_x (the minima over ||x_p|| <= k_x, k_K k_x).
bool uses_k_x(ConditionId id);

struct ConditionResult {
  ConditionId id = ConditionId::k45;
  std::string statement;    // the inequality, in words
  Interval value, threshold, margin;  // value > threshold; margin = value - threshold
  Truth truth = Truth::kUndecided;
  bool decides = true;      // false: reported for comparison only (the printed form of (46))
  std::string advice;       // what to change when it does not hold
  std::vector<ConstantId> uses;  // the constants it depends on: what to tighten when undecided
};

// The coefficient of ||xd_p|| ||x~_p|| in V-dot: k_K k_x of (26) plus ||alpha B_skew - K_skew||,
// the cross term of non-symmetric suspension matrices that (26) omits. The one formula the
// conditions (in intervals) and the region estimate (in any scalar) share.
template <class S>
S suspension_coupling(const S& k_K, const S& k_x, const S& skew_K, const S& skew_B, const S& alpha) {
  return k_K * k_x + skew_K + alpha * skew_B;
}

// Enclosures of the constants the conditions use, with the sides that are provable: the
// supremum-type constants are [witness value, proven bound]; the infima over ||x_p|| <= k_x
// are [proven bound, witness value], the witness counting only if it lies within the smallest
// possible k_x (else the enclosure is unbounded above).
struct ConditionConstants {
  Interval lambda_max_H, k_g, k_K, k_x, K_min, B_min;
  // max ||skew part|| of K_s and B_s over the passive domain (0 for symmetric suspensions).
  Interval skew_K{0.0}, skew_B{0.0};
  Interval coupling(const Interval& alpha) const { return suspension_coupling(k_K, k_x, skew_K, skew_B, alpha); }
  Interval k() const { return k_of_gravity_and_springs(k_g, k_K, k_x); }
  bool complete = true;     // false when a constant is not proven (e.g. k_x): all undecided
  std::string missing;
};
ConditionConstants condition_constants(const ConstantsReport& report);
// (48)-(50) are about a suspension: an InputError naming the model file when it has no passive
// coordinates.
void require_suspension(const RobotModel& robot);
// What (45)-(50) need: `--certify` computes these only (k_C, lambda_min_H, max_norm_g, k_B and
// the maxima of K_s, B_s enter the region estimate (59)-(60), not the conditions).
const std::vector<ConstantId>& constants_the_conditions_use();

struct AlphaRange {
  bool exists = false;      // certainly non-empty
  Interval lower, upper;    // enclosures of the two ends of (50)
  Interval stiffness_room;  // K - k: (49) and (50) need it > 0
  Interval discriminant;    // c^2 - 4b: (50) needs it > 0
};
// (50): (c - sqrt(c^2 - 4b))/2 < alpha < min(a, (c + sqrt(c^2 - 4b))/2), with
// a = sqrt((K - k)/lambda), b = (k_K k_x)^2 / (4 lambda (K - k)), c = B / lambda.
AlphaRange alpha_range(const ConditionConstants& c);

std::vector<ConditionResult> evaluate_conditions(const ConditionConstants& c, const Gains& gains, const Interval& alpha);

enum class Verdict { kCertified, kNotCertified, kInconclusive };
const char* to_string(Verdict v);
Verdict verdict_of(const std::vector<ConditionResult>& conditions);

// The alpha to certify with when the gains do not fix one: the point of the proven range (50)
// that maximises the smallest relative margin of the deciding conditions; always strictly inside
// that range when it is proven non-empty, also for gains that fail other conditions.
std::optional<double> choose_alpha(const ConditionConstants& c, const Gains& gains);

// The alpha a gains file is certified with: its own `alpha:` (an enclosure of the decimal), else
// choose_alpha's (1 when the range (50) is not proven non-empty), marked as chosen.
struct AlphaOfGains {
  double alpha = 1.0;
  Interval enclosure{1.0};
  bool chosen = false;
};
AlphaOfGains alpha_of_gains(const ConditionConstants& c, const Gains& gains);
// The same rule before there are gains (fbverify tune): only the conditions that do not depend
// on them count, (48), (49) and (50), so the alpha leaves the most room to the suspension.
std::optional<double> choose_suspension_alpha(const ConditionConstants& c);

}  // namespace fbv
