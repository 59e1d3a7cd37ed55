#include "fbv/simulate/experiment.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <random>

#include "fbv/dynamics/passive_equilibrium.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv {
namespace {

// Residual accepted as an equilibrium, in N (or N m): far below any force that moves the base
// visibly (the suspensions' stiffnesses are >= 100 N/m), far above Newton's rounding floor.
constexpr double kEquilibriumResidual = 1e-9;

std::vector<double> column(const std::vector<ClosedLoopState>& trajectory, int coordinate) {
  std::vector<double> v;
  v.reserve(trajectory.size());
  for (const auto& s : trajectory) v.push_back(s.x[coordinate]);
  return v;
}

ScenarioResult score(const RobotModel& robot, const Scenario& scenario, const std::vector<ClosedLoopState>& trajectory,
                     int keep_every) {
  const int np = robot.n_passive;
  ScenarioResult r;
  r.passive_equilibrium = base_equilibrium(robot, scenario.target);
  r.peak_passive = Eigen::VectorXd::Zero(np);
  r.diverged = !trajectory.back().x.allFinite() || !trajectory.back().xd.allFinite();
  for (const auto& s : trajectory) {
    for (int i = 0; i < robot.nq(); ++i) r.left_domain = r.left_domain || !robot.coordinates[i].admits(s.x[i]);
    if (s.x.allFinite()) r.peak_passive = r.peak_passive.cwiseMax(s.x.head(np).cwiseAbs());
  }
  if (!r.diverged) {
    std::vector<double> t;
    for (const auto& s : trajectory) t.push_back(s.t);
    for (int j = 0; j < robot.n_active; ++j)
      r.joints.push_back(step_response(t, column(trajectory, np + j), scenario.initial.x[np + j], scenario.target[j]));
    std::vector<std::vector<double>> base;
    for (int i = 0; i < np; ++i) base.push_back(column(trajectory, i));
    r.base_settling_time = settling_time_of_all(
        t, base, {r.passive_equilibrium.data(), static_cast<std::size_t>(np)}, kBaseSettlingBand);
  }
  if (keep_every > 0)
    for (std::size_t k = 0; k < trajectory.size(); ++k)
      if (k % keep_every == 0 || k + 1 == trajectory.size()) r.trajectory.push_back(trajectory[k]);
  return r;
}

}  // namespace

double unit_uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

Eigen::VectorXd base_equilibrium(const RobotModel& robot, const Eigen::VectorXd& x_a) {
  const int np = robot.n_passive;
  Eigen::VectorXd x(robot.nq());
  x << Eigen::VectorXd::Zero(np), x_a;
  const ModelTpl<double> point = robot.rigid.cast<double>();
  const auto solved = newton_passive_equilibrium(robot, point, x);
  const std::string arm = coordinate_values(robot, x_a, np);
  if (!solved) throw InputError({robot.model_file.string()}, "no base equilibrium found for the arm at" + arm);
  const double residual = passive_equilibrium_residual<double>(robot, point, *solved).norm();
  bool in_domain = true;
  for (int i = 0; i < np; ++i) in_domain = in_domain && robot.coordinates[i].admits((*solved)[i]);
  if (!(residual <= kEquilibriumResidual) || !in_domain)
    throw InputError({robot.model_file.string()},
                     fmt::format("no base equilibrium inside the passive domain for the arm at{} (Newton's method "
                                 "ends with residual {:.3g}): widen the passive ranges",
                                 arm, residual));
  return solved->head(np);
}

ClosedLoopState rest_state(const RobotModel& robot, const Eigen::VectorXd& x_a) {
  ClosedLoopState s;
  s.x.resize(robot.nq());
  s.x << base_equilibrium(robot, x_a), x_a;
  s.xd = Eigen::VectorXd::Zero(robot.nq());
  s.a_hat = Eigen::VectorXd::Zero(robot.n_active);
  return s;
}

Eigen::VectorXd arm_start(const RobotModel& robot) {
  Eigen::VectorXd x_a(robot.n_active);
  for (int j = 0; j < robot.n_active; ++j) x_a[j] = robot.coordinates[robot.n_passive + j].range.midpoint();
  return x_a;
}

std::vector<Eigen::VectorXd> spread_targets(const RobotModel& robot, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> targets(count, Eigen::VectorXd(robot.n_active));
  std::vector<int> slices(count);
  for (int j = 0; j < robot.n_active; ++j) {
    for (int k = 0; k < count; ++k) slices[k] = k;
    for (int k = count - 1; k > 0; --k) std::swap(slices[k], slices[rng() % (k + 1)]);  // Fisher-Yates
    const Interval& range = robot.coordinates[robot.n_passive + j].range;
    const double lo = range.lower(), width = range.upper() - range.lower();
    for (int k = 0; k < count; ++k) targets[k][j] = lo + width * (slices[k] + unit_uniform(rng)) / count;
  }
  return targets;
}

std::vector<Scenario> step_scenarios(const RobotModel& robot, const PidController& controller, int count,
                                     std::uint64_t seed, IntegralStart start) {
  const ClosedLoopState rest = rest_state(robot, arm_start(robot));
  std::vector<Scenario> scenarios;
  for (auto& target : spread_targets(robot, count, seed)) {
    Scenario s{std::move(target), rest};
    if (start == IntegralStart::kPidZero) s.initial.a_hat = -(rest.x.tail(robot.n_active) - s.target) / controller.alpha;
    scenarios.push_back(std::move(s));
  }
  return scenarios;
}

std::vector<ScenarioResult> run_scenarios(const RobotModel& robot, const MujocoModel& mujoco,
                                          const PidController& controller, const std::vector<Scenario>& scenarios,
                                          const SimulationOptions& options, int keep_every) {
  std::vector<ScenarioResult> results(scenarios.size());
  tbb::parallel_for(std::size_t(0), scenarios.size(), [&](std::size_t k) {
    PidController c = controller;
    c.target = scenarios[k].target;
    const ClosedLoop loop(robot, mujoco, std::move(c));
    results[k] = score(robot, scenarios[k], loop.simulate(scenarios[k].initial, options), keep_every);
  });
  return results;
}

ExperimentSummary summarize(const RobotModel& robot, const std::vector<ScenarioResult>& results) {
  ExperimentSummary s;
  s.mean_peak_passive = s.max_peak_passive = Eigen::VectorXd::Zero(robot.n_passive);
  int settled = 0;
  for (const auto& r : results) {
    if (r.base_settling_time) s.base_settling_time += *r.base_settling_time;
    else ++s.base_unsettled;
    s.left_domain += r.left_domain;
    s.diverged += r.diverged;
    s.mean_peak_passive += r.peak_passive / static_cast<double>(results.size());
    s.max_peak_passive = s.max_peak_passive.cwiseMax(r.peak_passive);
    for (const auto& j : r.joints) {
      ++s.responses;
      s.rms_error += j.rms_error;
      s.overshoot_percent += j.overshoot_percent;
      if (j.settling_time) {
        ++settled;
        s.settling_time += *j.settling_time;
      }
    }
  }
  s.unsettled = s.responses - settled;
  if (s.responses > 0) {
    s.rms_error /= s.responses;
    s.overshoot_percent /= s.responses;
  }
  s.settling_time = settled > 0 ? s.settling_time / settled : std::nan("");
  const int base_settled = static_cast<int>(results.size()) - s.base_unsettled;
  s.base_settling_time = base_settled > 0 ? s.base_settling_time / base_settled : std::nan("");
  return s;
}

}  // namespace fbv

namespace fbv {

MoveMeans move_means(const ScenarioResult& move) {
  const double nan = std::nan("");
  if (move.joints.empty()) return {nan, nan, nan};
  double rms = 0, settling = 0, overshoot = 0;
  bool settled = true;
  for (const auto& j : move.joints) {
    rms += j.rms_error;
    overshoot += j.overshoot_percent;
    if (j.settling_time) settling += *j.settling_time;
    else settled = false;
  }
  const auto n = static_cast<double>(move.joints.size());
  return {rms / n, settled ? settling / n : nan, overshoot / n};
}

std::vector<MetricChange> metric_changes(const RobotModel& robot, const ExperimentSummary& coarse,
                                         const ExperimentSummary& fine) {
  std::vector<MetricChange> changes;
  const auto add = [&](std::string name, double a, double b, double floor) {
    // NaN at both steps (no response settled at either) is no change.
    const double change = std::isnan(a) && std::isnan(b) ? 0.0 : std::fabs(a - b) / std::max(std::fabs(b), floor);
    changes.push_back({std::move(name), a, b, change});
  };
  add("RMS error", coarse.rms_error, fine.rms_error, 1e-12);
  add("settling time", coarse.settling_time, fine.settling_time, 1e-12);
  add("overshoot (%)", coarse.overshoot_percent, fine.overshoot_percent, 1.0);
  add("unsettled responses", coarse.unsettled, fine.unsettled, 1.0);
  for (int i = 0; i < robot.n_passive; ++i)
    add("mean peak |" + robot.coordinates[i].name + "|", coarse.mean_peak_passive[i], fine.mean_peak_passive[i], 1e-12);
  return changes;
}

}  // namespace fbv
