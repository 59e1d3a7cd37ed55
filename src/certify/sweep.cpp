#include "fbv/certify/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <utility>

#include "fbv/io/input_error.hpp"

namespace fbv {

namespace {

// The constants the verdict hangs on and that more search may tighten: those an undecided,
// deciding condition uses whose search ran out of budget (with k_x come the minima over its
// ball, which are searched over the ball of the k_x they get).
std::vector<ConstantId> constants_to_refine(const GainsVerdict& v) {
  std::vector<ConstantId> out;
  const auto add = [&out](ConstantId id) {
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  };
  for (const auto& c : v.conditions)
    if (c.decides && c.truth == Truth::kUndecided)
      for (const ConstantId id : c.uses)
        if (v.report.get(id).status != bnb::Status::kGapReached) add(id);
  if (std::find(out.begin(), out.end(), ConstantId::kKx) != out.end())
    for (const ConstantId ball : {ConstantId::kMinLambdaMinKs, ConstantId::kMinLambdaMinBs}) add(ball);
  return out;
}

}  // namespace

GainsVerdict certify_gains(const RobotModel& robot, const Gains& gains, const ConstantsOptions& options,
                           const std::vector<CertifiedConstant>& proven, double decide_within_seconds) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto& ids = constants_the_conditions_use();
  GainsVerdict v = verdict_on_constants(compute_constants(robot, options, ids, proven), gains);
  ConstantsOptions round = options;
  while (v.verdict == Verdict::kInconclusive && decide_within_seconds > 0) {
    const std::vector<ConstantId> refine = constants_to_refine(v);
    if (refine.empty()) break;
    round.time_limit_seconds *= 2;
    round.max_boxes *= 2;
    // The round's cost: each constant runs to its time limit at most (box budgets alone: unknown
    // in advance, so only the time spent so far counts).
    const double spent = std::chrono::duration<double>(Clock::now() - start).count();
    if (spent + round.time_limit_seconds * static_cast<double>(refine.size()) > decide_within_seconds) break;
    std::vector<CertifiedConstant> kept;
    for (const auto& c : v.report.constants)
      if (std::find(refine.begin(), refine.end(), c.id) == refine.end()) kept.push_back(c);
    std::vector<std::vector<ConstantId>> refinements = std::move(v.refinements);
    refinements.push_back(refine);
    v = verdict_on_constants(compute_constants(robot, round, ids, kept), gains);
    v.refinements = std::move(refinements);
  }
  return v;
}

GainsVerdict verdict_on_constants(ConstantsReport report, const Gains& gains) {
  GainsVerdict v;
  v.report = std::move(report);
  const ConditionConstants constants = condition_constants(v.report);
  const AlphaOfGains alpha = alpha_of_gains(constants, gains);
  v.alpha = alpha.alpha;
  v.alpha_enclosure = alpha.enclosure;
  v.alpha_chosen = alpha.chosen;
  v.conditions = evaluate_conditions(constants, gains, v.alpha_enclosure);
  v.alpha_range = alpha_range(constants);
  v.verdict = verdict_of(v.conditions);
  return v;
}

std::string limiting_conditions(const std::vector<ConditionResult>& conditions) {
  std::string out;
  for (const auto& c : conditions)
    if (c.decides && c.truth != Truth::kHolds)
      out += fmt::format("{}({}) {}, margin {:.4g}", out.empty() ? "" : "; ", to_string(c.id), to_string(c.truth),
                         c.truth == Truth::kViolated ? c.margin.upper() : c.margin.lower());
  return out;
}

SweepResult largest_certified(double lo, double hi, double tolerance, const std::function<SweepStep(double)>& step) {
  SweepResult r;
  auto test = [&](double x) {
    r.steps.push_back(step(x));
    const bool ok = r.steps.back().verdict == Verdict::kCertified;
    if (ok) r.certified = x;
    return ok;
  };
  r.first_failing = hi;
  if (test(hi)) return r;
  while (r.first_failing - lo > tolerance) {
    const double mid = 0.5 * (lo + r.first_failing);
    (test(mid) ? lo : r.first_failing) = mid;
  }
  return r;
}

RobotModel with_payload_mass_up_to(const RobotModel& robot, double m) {
  Payload p = *robot.payload;
  p.mass.high = Interval(m);
  return with_payload(robot, p);
}

const char* ParameterSweep::what() const {
  return parameter == SweptParameter::kPayloadMass ? "payload mass upper end (kg)" : "passive domain scale s";
}

ParameterSweep parameter_sweep(const RobotModel& robot, SweptParameter parameter, double sweep_max, double tolerance) {
  ParameterSweep s{parameter, 0.0, sweep_max, 0};
  if (parameter == SweptParameter::kPayloadMass) {
    if (!robot.payload || robot.payload->mass.is_point())
      throw InputError({robot.model_file.string()}, "--max-payload needs a `payload:` block with a mass range [lo, hi]");
    s.lo = robot.payload->mass.low.upper();
    s.hi = robot.payload->mass.high.lower();
  }
  s.tolerance = tolerance > 0 ? tolerance : 0.01 * (s.hi - s.lo);
  return s;
}

ParameterSweepResult sweep_certification(const RobotModel& robot, const Gains& gains, const ParameterSweep& sweep,
                                         const ConstantsOptions& options,
                                         const std::function<void(const SweepStep&)>& on_step) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  ParameterSweepResult r;
  r.sweep = largest_certified(sweep.lo, sweep.hi, sweep.tolerance, [&](double x) {
    const auto t0 = Clock::now();
    const RobotModel at = sweep.parameter == SweptParameter::kPayloadMass ? with_payload_mass_up_to(robot, x)
                                                                          : with_passive_domain_scaled(robot, x);
    const GainsVerdict v = certify_gains(at, gains, options);
    const SweepStep s{x, v.verdict, limiting_conditions(v.conditions),
                      std::chrono::duration<double>(Clock::now() - t0).count()};
    if (on_step) on_step(s);
    return s;
  });
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  r.all_certified = r.sweep.certified && *r.sweep.certified == sweep.hi;
  for (const auto& s : r.sweep.steps)
    if (s.verdict != Verdict::kCertified && s.value == r.sweep.first_failing) r.limited_by = s.limited_by;
  return r;
}

nlohmann::json sweep_json(const ParameterSweep& sweep, const ParameterSweepResult& r) {
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& s : r.sweep.steps)
    steps.push_back({{"value", s.value}, {"verdict", to_string(s.verdict)}, {"seconds", s.seconds}, {"limited_by", s.limited_by}});
  return {{"sweep", sweep.parameter == SweptParameter::kPayloadMass ? "max_payload" : "domain"},
          {"certified", r.sweep.certified ? nlohmann::json(*r.sweep.certified) : nlohmann::json()},
          {"first_failing", r.all_certified ? nlohmann::json() : nlohmann::json(r.sweep.first_failing)},
          {"limited_by", r.limited_by},
          {"steps", steps},
          {"seconds", r.seconds}};
}

}  // namespace fbv
