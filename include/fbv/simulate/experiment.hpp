// The paper's Section VI experiment (Table II, Fig. 6): the arm moves from rest to N target
// configurations under the PID controller; each move is scored by the step-response metrics
// of every active joint and by the base's excursions and settling. With
// SimulationOptions::planner the PID tracks the model-predictive planner's x_a,d(t) instead of
// the step; the metrics are still measured against the step's target, so the rows compare.
//
// A move is a Scenario: a target and an initial closed-loop state. step_scenarios gives the
// paper's moves (from rest, base at equilibrium, a^(0) = 0); any other set of initial states
// (e.g. samples of a region of attraction) runs through the same run_scenarios.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fbv/simulate/closed_loop.hpp"
#include "fbv/simulate/step_metrics.hpp"

namespace fbv {

struct Scenario {
  Eigen::VectorXd target;  // x_a,d
  ClosedLoopState initial;
};

// x_p* for the arm at x_a: the base equilibrium (32), by Newton's method from the preloaded
// rest position x_p = 0. Throws InputError if it does not converge inside the passive domain.
Eigen::VectorXd base_equilibrium(const RobotModel& robot, const Eigen::VectorXd& x_a);

// The arm at rest at x_a, the base at rest at its equilibrium for x_a, a^ = 0.
ClosedLoopState rest_state(const RobotModel& robot, const Eigen::VectorXd& x_a);

// Where the controller's integral starts for a step from x_a(0) to x_a,d (docs/simulation.md):
//   kAdaptiveZero  a^(0) = 0 (the paper's Fig. 6 and the theorem's natural start): (6) with its
//                  integral at -x~_a(0)/alpha, a kick that the slow integral mode then unwinds;
//   kPidZero       int x~_a = 0 at t = 0, i.e. a^(0) = -x~_a(0)/alpha: (6) as a PID
//                  implementation (ROS control_toolbox) runs it after a new set point.
// For the paper's own runs both are the same: its planner starts the desired trajectory at the
// current state, x~_a(0) = 0.
enum class IntegralStart { kAdaptiveZero, kPidZero };

// The arm's start for the step experiment: the centre of the active domain.
Eigen::VectorXd arm_start(const RobotModel& robot);

// A uniform double in [0, 1) from the top 53 bits of one draw: the same on every platform, unlike
// std::uniform_real_distribution.
double unit_uniform(std::mt19937_64& rng);

// `count` targets spread over the active domain by Latin hypercube sampling: along every active
// coordinate, each of `count` equal slices of its range holds exactly one target. Deterministic
// for a seed on every platform (mt19937_64 and our own shuffle, no std:: distributions).
std::vector<Eigen::VectorXd> spread_targets(const RobotModel& robot, int count, std::uint64_t seed);

// From rest at arm_start to each of spread_targets; a^(0) as `start` says.
std::vector<Scenario> step_scenarios(const RobotModel& robot, const PidController& controller, int count,
                                     std::uint64_t seed, IntegralStart start = IntegralStart::kAdaptiveZero);

// The base has settled when every passive coordinate stays within this distance (m, rad) of
// x_p* at the target: an absolute band, so that a planner that shrinks the excursions is not
// also judged by a tighter band (a relative band would scale with them).
inline constexpr double kBaseSettlingBand = 1e-3;

struct ScenarioResult {
  Eigen::VectorXd passive_equilibrium;  // x_p* at the target
  std::vector<StepResponse> joints;     // per active joint (empty if the run diverged)
  Eigen::VectorXd peak_passive;         // max_t |x_p,i(t)| from the preloaded rest position
  // The first time after which |x_p,i - x_p,i*| <= kBaseSettlingBand for every i; none if the
  // base is still outside the band at the end (or the run diverged).
  std::optional<double> base_settling_time;
  bool left_domain = false;             // some recorded state outside the domain D
  bool diverged = false;                // the state became non-finite
  std::vector<ClosedLoopState> trajectory;  // every keep_every-th step and the last, if asked for
};

// Runs every scenario with `controller`'s gains (its target replaced by each scenario's), in
// parallel, each with options.planner's planned reference if set; results in scenario order. The metrics use every step; keep_every > 0 keeps every
// keep_every-th state (for CSV files and plots).
std::vector<ScenarioResult> run_scenarios(const RobotModel& robot, const MujocoModel& mujoco,
                                          const PidController& controller, const std::vector<Scenario>& scenarios,
                                          const SimulationOptions& options, int keep_every = 0);

// Table II's row: means over every (scenario, active joint) step response, the settling time
// over the settled ones; the passive peaks' mean and maximum over the scenarios; the base's
// settling time averaged over the moves whose base settled (NaN if none), base_unsettled the others.
struct ExperimentSummary {
  double rms_error = 0, settling_time = 0, overshoot_percent = 0;
  int responses = 0, unsettled = 0, left_domain = 0, diverged = 0;
  double base_settling_time = 0;
  int base_unsettled = 0;
  Eigen::VectorXd mean_peak_passive, max_peak_passive;
};

ExperimentSummary summarize(const RobotModel& robot, const std::vector<ScenarioResult>& results);

// One move's means over its active joints (a row of `simulate --verbose`); the settling time is
// NaN when one of them did not settle.
struct MoveMeans {
  double rms_error = 0, settling_time = 0, overshoot_percent = 0;
};
MoveMeans move_means(const ScenarioResult& move);

}  // namespace fbv

namespace fbv {

// One metric of ExperimentSummary at two time steps: the convergence check "halving the step
// changes the metrics by < 1%". The change is relative to max(|fine|, floor): overshoot has a
// floor of 1 percentage point (0.004% against 0.005% is no change worth a verdict), the others
// a floor far below any value they take.
inline constexpr double kStepConvergenceTolerance = 0.01;
struct MetricChange {
  std::string name;
  double coarse = 0, fine = 0, relative_change = 0;
  bool converged() const { return relative_change < kStepConvergenceTolerance; }
};
std::vector<MetricChange> metric_changes(const RobotModel& robot, const ExperimentSummary& coarse,
                                         const ExperimentSummary& fine);

}  // namespace fbv
