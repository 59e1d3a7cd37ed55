#include "fbv/certify/sweep.hpp"

#include <utility>

#include <fmt/format.h>

namespace fbv {

GainsVerdict certify_gains(const RobotModel& robot, const Gains& gains, const ConstantsOptions& options) {
  return verdict_on_constants(compute_constants(robot, options, constants_the_conditions_use()), gains);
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
      out += fmt::format("{}({}) {}, margin {:.4g}", out.empty() ? "" : "; ", c.id, to_string(c.truth),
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

}  // namespace fbv
