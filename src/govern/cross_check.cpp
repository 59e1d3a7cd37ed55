#include "fbv/govern/cross_check.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "fbv/simulate/experiment.hpp"
#include "fbv/simulate/step_metrics.hpp"

namespace fbv {
namespace {

// Table II's settling times are read off samples 1 ms apart: finer than the 2% band moves.
constexpr double kTraceSample = 1e-3;

// From `state` under `start_set_point`, the i-th set point held from its time to the next
// one's (the last to `end`), the switch applied at each; W of the held set point at every step, the trace every
// kTraceSample.
MoveTrace replay(const RobotModel& robot, const MujocoModel& mujoco, const ReferenceGovernor& governor,
                 ClosedLoopState state, const Eigen::VectorXd& start_set_point,
                 const std::vector<GovernedSetPoint>& set_points, double end, double h) {
  MoveTrace out;
  const double level = governor.region().sound.level;
  const long sample_every = std::max(1L, std::lround(kTraceSample / h));
  long step = 0;
  for (std::size_t i = 0; i < set_points.size(); ++i) {
    state = governor.switched(state, i > 0 ? set_points[i - 1].set_point : start_set_point, set_points[i].set_point);
    const double until = i + 1 < set_points.size() ? set_points[i + 1].t : end;
    PidController c = governor.controller();
    c.target = set_points[i].set_point;
    const LyapunovFunction w(robot, c);
    const long steps = std::lround((until - set_points[i].t) / h);
    const std::vector<ClosedLoopState> run =
        ClosedLoop(robot, mujoco, c).simulate(state, {.time_step = h, .duration = static_cast<double>(steps) * h});
    for (std::size_t k = 0; k < run.size(); ++k) {
      const ClosedLoopState& s = run[k];
      if (!s.x.allFinite() || !s.xd.allFinite()) {
        out.finite = false;
        return out;
      }
      const double w_over_level = w(s) / level;
      out.max_w = std::fmax(out.max_w, w_over_level);
      for (int j = 0; j < robot.nq(); ++j) out.left_domain = out.left_domain || !robot.coordinates[j].admits(s.x[j]);
      if ((i == 0 && k == 0) || (k > 0 && ++step % sample_every == 0)) {
        out.t.push_back(static_cast<double>(step) * h);
        out.w.push_back(w_over_level);
        out.x_a.push_back(s.x.tail(robot.n_active));
        out.x_p.push_back(s.x.head(robot.n_passive));
        out.set_point.push_back(c.target);
      }
    }
    state = run.back();
    state.t = set_points[i].t + static_cast<double>(steps) * h;
  }
  return out;
}

// The mean over the active joints of Table II's settling time from `start` to `target`; NaN when
// one does not settle.
double settling(const MoveTrace& r, const Eigen::VectorXd& start, const Eigen::VectorXd& target) {
  if (r.t.size() < 2 || !r.finite) return std::nan("");
  double sum = 0;
  for (Eigen::Index j = 0; j < target.size(); ++j) {
    if (start[j] == target[j]) continue;
    std::vector<double> x(r.x_a.size());
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = r.x_a[k][j];
    const auto s = step_response(r.t, x, start[j], target[j]).settling_time;
    if (!s) return std::nan("");
    sum += *s;
  }
  return sum / static_cast<double>(target.size());
}

double or_nan(const std::optional<double>& v) { return v ? *v : std::nan(""); }

// When every passive coordinate has settled within kBaseSettlingBand of x_p* (the latest of
// them); NaN when one has not.
double base_settling(const MoveTrace& r, const Eigen::VectorXd& x_p_star) {
  if (r.t.size() < 2 || !r.finite) return std::nan("");
  std::vector<std::vector<double>> x(x_p_star.size(), std::vector<double>(r.x_p.size()));
  for (std::size_t k = 0; k < r.x_p.size(); ++k)
    for (Eigen::Index i = 0; i < x_p_star.size(); ++i) x[i][k] = r.x_p[k][i];
  return or_nan(settling_time_of_all(r.t, x, {x_p_star.data(), static_cast<std::size_t>(x_p_star.size())}, kBaseSettlingBand));
}

}  // namespace

std::vector<Eigen::VectorXd> governed_targets(const RobotModel& robot, double margin, int count, std::uint64_t seed) {
  std::vector<Eigen::VectorXd> targets = spread_targets(robot, count, seed);
  for (auto& q : targets)
    for (int j = 0; j < robot.n_active; ++j) {
      const Coordinate& c = robot.coordinates[robot.n_passive + j];
      if (c.periodic()) continue;
      const double lo = c.range.lower(), hi = c.range.upper();
      q[j] = (lo + margin) + (q[j] - lo) / (hi - lo) * ((hi - margin) - (lo + margin));
    }
  return targets;
}

MoveComparison compare_move(const RobotModel& robot, const MujocoModel& mujoco, const ReferenceGovernor& governor,
                            const Eigen::VectorXd& start, const Eigen::VectorXd& target, const CrossCheckOptions& o) {
  MoveComparison m;
  const ClosedLoopState rest = governor.rest(start);
  m.schedule = governor.schedule(mujoco, rest, start, target, o.governor);
  if (m.schedule.reached())
    m.governed = replay(robot, mujoco, governor, rest, start, m.schedule.set_points,
                        m.schedule.time_reached + o.governor.settle_time, o.replay_time_step);
  const ClosedLoopState jumped = governor.switched(rest, start, target);
  m.step_check = governor.check(jumped, target);
  m.step = replay(robot, mujoco, governor, jumped, target, {{0.0, target, 1.0, m.step_check.bound}}, o.step_duration,
                  o.replay_time_step);
  if (o.planner) {
    PidController c = governor.controller();
    c.target = target;
    const SimulationOptions planned{.time_step = o.replay_time_step, .duration = o.step_duration, .planner = o.planner};
    m.planned = run_scenarios(robot, mujoco, c, {Scenario{target, rest}}, planned).front();
  }
  return m;
}

CrossCheck cross_check(const RobotModel& robot, const MujocoModel& mujoco, const ReferenceGovernor& governor,
                       const CrossCheckOptions& o) {
  CrossCheck c;
  c.level = governor.region().sound.level;
  c.start = arm_start(robot);
  const std::vector<Eigen::VectorXd> targets =
      governed_targets(robot, active_target_margin(governor.region()), o.targets, o.seed);
  c.outcomes.resize(targets.size());
  const double tol = o.tolerance.relative + o.tolerance.absolute / c.level;  // on W / level
  tbb::parallel_for(std::size_t(0), targets.size(), [&](std::size_t k) {
    TargetOutcome& t = c.outcomes[k];
    t.target = targets[k];
    const MoveComparison m = compare_move(robot, mujoco, governor, c.start, t.target, o);
    t.refused = m.schedule.refused;
    t.set_points = m.schedule.set_points.size();
    if (m.schedule.reached()) {
      t.time_reached = m.schedule.time_reached;
      t.governed_max_w = m.governed.max_w;
      t.governed_outside = !m.governed.finite || m.governed.max_w > 1 + tol;
      t.governed_settling = settling(m.governed, c.start, t.target);
    }
    t.step_admissible = m.step_check.admissible;
    t.step_bound = m.step_check.bound / c.level;
    t.step_w0 = m.step.w.empty() ? std::nan("") : m.step.w.front();
    t.step_max_w = m.step.max_w;
    t.step_outside = !m.step.finite || m.step.max_w > 1 + tol;
    t.step_left_domain = !m.step.finite || m.step.left_domain;
    t.step_settling = settling(m.step, c.start, t.target);
    const Eigen::VectorXd x_p_star = base_equilibrium(robot, t.target);
    t.governed_base_settling = base_settling(m.governed, x_p_star);
    t.step_base_settling = base_settling(m.step, x_p_star);
    if (m.planned) {
      t.planned_settling = m.planned->diverged ? std::nan("") : move_means(*m.planned).settling_time;
      t.planned_base_settling = or_nan(m.planned->base_settling_time);
    }
  });
  for (const TargetOutcome& t : c.outcomes) {
    c.scheduled += t.refused.empty();
    c.governed_outside += t.governed_outside;
    if (t.step_admissible) {
      c.steps_admitted_outside += t.step_outside;
      continue;
    }
    ++c.steps_refused;
    c.refused_steps_outside_at_start += !(t.step_w0 <= 1);
    c.refused_steps_outside += t.step_outside;
    c.refused_steps_left_domain += t.step_left_domain;
  }
  return c;
}

namespace {

struct Mean {
  double sum = 0;
  int count = 0, missing = 0;
  void add(double v) { std::isnan(v) ? ++missing : (sum += v, ++count); }
  double value() const { return count ? sum / count : std::nan(""); }
};

struct Settling {
  Mean governed, step, planned, governed_base, step_base, planned_base;
};

Settling settling_means(const CrossCheck& c) {
  Settling s;
  for (const TargetOutcome& t : c.outcomes) {
    if (t.refused.empty()) s.governed.add(t.governed_settling), s.governed_base.add(t.governed_base_settling);
    s.step.add(t.step_settling);
    s.step_base.add(t.step_base_settling);
    s.planned.add(t.planned_settling);
    s.planned_base.add(t.planned_base_settling);
  }
  return s;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json mean_json(const Mean& m) { return {{"mean", number(m.value())}, {"settled", m.count}, {"not_settled", m.missing}}; }

}  // namespace

nlohmann::json cross_check_json(const RobotModel& robot, const CrossCheck& c, const CrossCheckOptions& o) {
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetOutcome& t : c.outcomes) {
    nlohmann::json j = {{"target", std::vector<double>(t.target.data(), t.target.data() + t.target.size())},
                        {"scheduled", t.refused.empty()},
                        {"set_points", t.set_points},
                        {"time_reached", number(t.time_reached)},
                        {"governed_max_W_over_level", number(t.governed_max_w)},
                        {"governed_outside", t.governed_outside},
                        {"governed_settling", number(t.governed_settling)},
                        {"step_admissible", t.step_admissible},
                        {"step_W_bound_over_level", number(t.step_bound)},
                        {"step_W0_over_level", number(t.step_w0)},
                        {"step_max_W_over_level", number(t.step_max_w)},
                        {"step_outside", t.step_outside},
                        {"step_left_domain", t.step_left_domain},
                        {"step_settling", number(t.step_settling)},
                        {"planned_settling", number(t.planned_settling)},
                        {"governed_base_settling", number(t.governed_base_settling)},
                        {"step_base_settling", number(t.step_base_settling)},
                        {"planned_base_settling", number(t.planned_base_settling)}};
    if (!t.refused.empty()) j["refused"] = t.refused;
    targets.push_back(j);
  }
  const Settling s = settling_means(c);
  nlohmann::json names = nlohmann::json::array();
  for (int j = 0; j < robot.n_active; ++j) names.push_back(robot.coordinates[robot.n_passive + j].name);
  return {{"model", robot.model_file.string()},
          {"level", c.level},
          {"joint_names", names},
          {"start", std::vector<double>(c.start.data(), c.start.data() + c.start.size())},
          {"targets", o.targets},
          {"seed", o.seed},
          {"period", o.governor.period},
          {"prediction_time_step", o.governor.time_step},
          {"replay_time_step", o.replay_time_step},
          {"step_duration", o.step_duration},
          {"settle_time", o.governor.settle_time},
          {"scheduled", c.scheduled},
          {"governed_outside", c.governed_outside},
          {"steps_refused", c.steps_refused},
          {"refused_steps_outside_at_start", c.refused_steps_outside_at_start},
          {"refused_steps_outside", c.refused_steps_outside},
          {"refused_steps_left_domain", c.refused_steps_left_domain},
          {"steps_admitted_outside", c.steps_admitted_outside},
          {"planner", o.planner ? "mpc" : "none"},
          {"settling", {{"governed", mean_json(s.governed)}, {"step", mean_json(s.step)}, {"planned", mean_json(s.planned)}}},
          {"base_settling",
           {{"governed", mean_json(s.governed_base)}, {"step", mean_json(s.step_base)}, {"planned", mean_json(s.planned_base)}}},
          {"outcomes", targets}};
}

void print_cross_check(std::ostream& out, const RobotModel& robot, const CrossCheck& c, const CrossCheckOptions& o) {
  const Settling s = settling_means(c);
  double max_w = 0;
  for (const TargetOutcome& t : c.outcomes)
    if (t.refused.empty()) max_w = std::fmax(max_w, t.governed_max_w);
  out << fmt::format("model {}: {} targets (seed {}), region level {:.6g}; decisions every {:g} s, prediction step {:g} s, "
                     "replay step {:g} s\n",
                     robot.name, c.outcomes.size(), o.seed, c.level, o.governor.period, o.governor.time_step,
                     o.replay_time_step);
  out << fmt::format("governed: {} scheduled, {} refused; replayed with W at every step: {} left the region (largest "
                     "W / level {:.4g})\n",
                     c.scheduled, c.outcomes.size() - c.scheduled, c.governed_outside, max_w);
  out << fmt::format("plain steps: {} refused by the governor; of these {} start outside the level set (W(0) > level), "
                     "{} exceed the level at some time, {} leave the domain D; admitted steps exceeding it: {}\n",
                     c.steps_refused, c.refused_steps_outside_at_start, c.refused_steps_outside,
                     c.refused_steps_left_domain, c.steps_admitted_outside);
  const auto mean = [](const Mean& m) {
    return fmt::format("{} s ({} settled, {} not)", std::isnan(m.value()) ? std::string("-") : fmt::format("{:.3g}", m.value()),
                       m.count, m.missing);
  };
  out << fmt::format("settling time (active joints, 2% band): governed {}; plain steps {}{}\n", mean(s.governed),
                     mean(s.step), o.planner ? "; planned (MPC) " + mean(s.planned) : "");
  out << fmt::format("base settling time ({:g} band): governed {}; plain steps {}{}\n", kBaseSettlingBand,
                     mean(s.governed_base), mean(s.step_base), o.planner ? "; planned (MPC) " + mean(s.planned_base) : "");
  for (const TargetOutcome& t : c.outcomes)
    if (!t.refused.empty()) out << "refused: " << t.refused << "\n";
}

}  // namespace fbv
