// The verdict on a gains file as a function of one model parameter: the largest payload mass
// (`certify --max-payload`) or passive-domain scale (`certify --sweep-domain`) for which the gains
// stay certified, by bisection, each step recomputing every constant.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fbv/conditions/conditions.hpp"
#include "fbv/constants/constants.hpp"

namespace fbv {

// The verdict on one robot and gains, with what it rests on (alpha from the gains file, or
// chosen by choose_alpha when it gives none).
struct GainsVerdict {
  ConstantsReport report;
  double alpha = 1;
  bool alpha_chosen = false;
  Interval alpha_enclosure;
  std::vector<ConditionResult> conditions;
  Verdict verdict = Verdict::kInconclusive;
  AlphaRange alpha_range;  // (50) for the certified constants
  // The rounds certify_gains refined an inconclusive verdict in, and each round's constants.
  std::vector<std::vector<ConstantId>> refinements;
};
// `proven`: constants already proven for this robot, taken instead of searched (compute_constants).
// `decide_within_seconds` > 0 refines an inconclusive verdict: while a deciding condition is
// undecided and a constant it uses ran out of budget, those constants are searched again with
// twice the time limit and box budget (the others kept), until the verdict is decided, nothing is
// left to refine, or the next round could end after `decide_within_seconds` of wall time in all.
// Only more search: each round's verdict is as rigorous as the first.
GainsVerdict certify_gains(const RobotModel& robot, const Gains& gains, const ConstantsOptions& options,
                           const std::vector<CertifiedConstant>& proven = {}, double decide_within_seconds = 0);
// The verdict on gains from constants already certified for the same model (tune --cert).
GainsVerdict verdict_on_constants(ConstantsReport report, const Gains& gains);

// The deciding conditions that do not hold, e.g. "(46) violated, margin -26.6".
std::string limiting_conditions(const std::vector<ConditionResult>& conditions);

struct SweepStep {
  double value = 0;
  Verdict verdict = Verdict::kInconclusive;
  std::string limited_by;  // limiting_conditions at this value
  double seconds = 0;
};

struct SweepResult {
  std::optional<double> certified;  // the largest value tested that certified
  double first_failing = 0;         // the smallest value tested that did not (= hi if all did)
  std::vector<SweepStep> steps;     // in the order tested
};

// Tests hi, then bisects [lo, hi] until the bracket is at most `tolerance` wide. It assumes what
// holds for exact constants: certified at x implies certified below x (a smaller range is
// contained in a larger one). lo itself is not tested: if no step certifies, nothing is claimed.
SweepResult largest_certified(double lo, double hi, double tolerance, const std::function<SweepStep(double)>& step);

// The robot whose payload mass range is [its lower end, m] (COM box and inertia bound kept).
RobotModel with_payload_mass_up_to(const RobotModel& robot, double m);

// What `certify --max-payload` and `--sweep-domain` search: the payload mass range's upper end,
// from its lower end up to the declared one, or a factor s on the passive box about the rest
// point, in (0, sweep_max].
enum class SweptParameter { kPayloadMass, kDomainScale };
struct ParameterSweep {
  SweptParameter parameter = SweptParameter::kDomainScale;
  double lo = 0, hi = 1, tolerance = 0.01;
  const char* what() const;  // "payload mass upper end (kg)", "passive domain scale s"
};
// `tolerance` 0: 1% of the range. Throws InputError naming the model file when a payload sweep
// has no payload mass range to sweep.
ParameterSweep parameter_sweep(const RobotModel& robot, SweptParameter parameter, double sweep_max, double tolerance);

struct ParameterSweepResult {
  SweepResult sweep;
  bool all_certified = false;  // the range's upper end certifies
  std::string limited_by;      // the conditions that fail at first_failing
  double seconds = 0;
};
// Each step certifies the robot at that value from scratch; on_step sees every step as it ends.
ParameterSweepResult sweep_certification(const RobotModel& robot, const Gains& gains, const ParameterSweep& sweep,
                                         const ConstantsOptions& options,
                                         const std::function<void(const SweepStep&)>& on_step = {});
// `certify --max-payload --json` / `--sweep-domain --json`: {sweep, certified, first_failing
// (null when everything certified), limited_by, steps, seconds}.
nlohmann::json sweep_json(const ParameterSweep& sweep, const ParameterSweepResult& r);

}  // namespace fbv
