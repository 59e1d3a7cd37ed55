// `fbverify govern GAINS --cross-check N` (docs/planning.md): the governor's schedules to N
// targets replayed in MuJoCo, beside the plain steps to the same targets.
//   governed  each schedule is replayed (at the prediction's RK4 step unless told otherwise); W
//             (V - V(x_d) of the set point held at the time, in double) is evaluated at every step
//             and must stay below the region's level: the region's theorem between decisions, and
//             at another step than the prediction's, the schedule's robustness to its error;
//   plain     the set point jumps to the target at t = 0. The governor's test of that jump is
//             reported; for the jumps it refuses, whether the simulated W ever exceeds the level
//             (the state outside the proven level set: nothing is then proven), and whether the
//             state leaves the domain D the constants hold on.
// Both are scored by the active joints' settling time (Table II's 2% band of the whole move) and
// the base's (kBaseSettlingBand around x_p*); with a planner, so is its move to each target.
// Targets: a Latin hypercube over the active ranges less the region's margin, from the centre.
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <vector>

#include "fbv/govern/reference_governor.hpp"
#include "fbv/simulate/experiment.hpp"
#include "fbv/simulate/region_check.hpp"

namespace fbv {

struct CrossCheckOptions {
  int targets = 200;
  std::uint64_t seed = 1;
  GovernorOptions governor;
  double replay_time_step = kDefaultTimeStep;  // the replay's RK4 step
  double step_duration = 10;  // s, plain steps
  // W exceeds the level when W > level + relative |level| + absolute: the integrator's error.
  LyapunovTolerance tolerance;
  // Set: each target also by the model-predictive planner (simulate --planner mpc), scored alike.
  std::optional<MpcOptions> planner;
};

struct TargetOutcome {
  Eigen::VectorXd target;
  std::string refused;  // the governor's refusal of the move; empty: scheduled
  std::size_t set_points = 0;
  double time_reached = std::numeric_limits<double>::quiet_NaN();
  double governed_max_w = 0;  // over the replay, relative to the level
  bool governed_outside = false;
  double governed_settling = std::numeric_limits<double>::quiet_NaN();
  bool step_admissible = false;  // the governor's test of the plain step at t = 0
  double step_bound = 0;         // its proven bound of W, relative to the level
  double step_w0 = 0, step_max_w = 0;  // simulated W after the jump and its maximum, relative to the level
  bool step_outside = false, step_left_domain = false;
  double step_settling = std::numeric_limits<double>::quiet_NaN();
  double planned_settling = std::numeric_limits<double>::quiet_NaN();
  // The base's settling time (every passive coordinate within kBaseSettlingBand of x_p*).
  double governed_base_settling = std::numeric_limits<double>::quiet_NaN();
  double step_base_settling = std::numeric_limits<double>::quiet_NaN();
  double planned_base_settling = std::numeric_limits<double>::quiet_NaN();
};

struct CrossCheck {
  double level = 0;
  Eigen::VectorXd start;
  std::vector<TargetOutcome> outcomes;  // in target order
  int scheduled = 0, governed_outside = 0;
  int steps_refused = 0, refused_steps_outside_at_start = 0, refused_steps_outside = 0, refused_steps_left_domain = 0;
  int steps_admitted_outside = 0;  // admitted plain steps whose W exceeded the level: must be 0
};

// A move's time series every 1 ms: W / level of the set point held at the time, x_a, the set point.
struct MoveTrace {
  std::vector<double> t, w;
  std::vector<Eigen::VectorXd> x_a, x_p, set_point;
  double max_w = -std::numeric_limits<double>::infinity();  // over every step, relative to the level
  bool left_domain = false, finite = true;
};

// One target both ways: the governor's schedule replayed (when it reaches the target) and the
// plain step with the governor's test of it.
struct MoveComparison {
  GovernedSchedule schedule;
  MoveTrace governed, step;
  SetPointCheck step_check;
  std::optional<ScenarioResult> planned;  // with options.planner
};
MoveComparison compare_move(const RobotModel& robot, const MujocoModel& mujoco, const ReferenceGovernor& governor,
                            const Eigen::VectorXd& start, const Eigen::VectorXd& target, const CrossCheckOptions& options);

CrossCheck cross_check(const RobotModel& robot, const MujocoModel& mujoco, const ReferenceGovernor& governor,
                       const CrossCheckOptions& options);

// The targets: deterministic for a seed (spread_targets mapped into the ranges less `margin`).
std::vector<Eigen::VectorXd> governed_targets(const RobotModel& robot, double margin, int count, std::uint64_t seed);

nlohmann::json cross_check_json(const RobotModel& robot, const CrossCheck& c, const CrossCheckOptions& options);
void print_cross_check(std::ostream& out, const RobotModel& robot, const CrossCheck& c, const CrossCheckOptions& options);

}  // namespace fbv
