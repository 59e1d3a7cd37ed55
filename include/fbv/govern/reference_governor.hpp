// The reference governor (`fbverify govern`, docs/planning.md): a set-point schedule from a
// state to a target along which the closed loop stays inside the proven region {W < level} of
// `fbverify region` (W = V - V(x_d), V of (15)).
//
// The region is positively invariant for a fixed set point. So at each decision time the set
// point r moves towards the target by the largest fraction whose region still contains the
// state, measured relative to the new set point; otherwise it is held. The test is interval
// arithmetic throughout: the new set point's base equilibrium is enclosed by Krawczyk's test, and
// W is bounded above by xi_sound over the enclosed norms plus an enclosure of the integral term.
// Between decisions the set point is held, and the region's theorem keeps the state inside.
// Each decision is proven for the state it is made from. The offline schedule takes these states
// from the MuJoCo closed loop (the plant's model); a node that re-decides from measured states
// carries the proof over to the real plant.
//
// The PID keeps its integral across a change of set point (as ROS control_toolbox does):
// in the form (8)-(9), a^ jumps by (r_new - r)/alpha. The test sees the state after the jump.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "fbv/region/region.hpp"
#include "fbv/simulate/closed_loop.hpp"

namespace fbv {

struct SetPointCheck {
  bool admissible = false;
  double bound = std::numeric_limits<double>::infinity();  // proven upper bound of W after the switch
  std::string why;  // when not admissible
};

struct GovernorOptions {
  double period = 0.01;       // s between decisions
  double max_time = 300;      // s: a schedule that has not reached the target by then is refused
  int bisections = 6;         // the fraction's resolution: 2^-bisections of the fraction taken
  double settle_time = 5;     // s of prediction after the last change of set point
  double time_step = kDefaultTimeStep;
  int keep_every = 50;        // predicted states kept (every keep_every-th integration step)
};

struct GovernedSetPoint {
  double t = 0;
  Eigen::VectorXd set_point;
  double fraction = 1;  // of the remaining way to the target taken at t
  double bound = 0;     // proven upper bound of W at t, after the switch
};

struct GovernedSchedule {
  std::string refused;  // empty when the schedule reaches the target
  Eigen::VectorXd start_set_point;           // the set point before the schedule
  std::vector<GovernedSetPoint> set_points;  // increasing times; the first at the start
  std::vector<ClosedLoopState> predicted;    // the states the decisions were made from (kept ones)
  double time_reached = std::numeric_limits<double>::quiet_NaN();  // of the target's set point
  bool reached() const { return refused.empty(); }
};

class ReferenceGovernor {
 public:
  // The controller's gains (its target is ignored) must be those the region was computed for;
  // throws InputError naming `region_source` when the region's alpha does not hold them.
  ReferenceGovernor(const RobotModel& robot, const RegionResult& region, const PidController& controller,
                    const std::string& region_source);

  // Why `set_point` can never be used: beyond the active ranges less the region's margin, or
  // no base equilibrium proven for it; empty when it can.
  std::string unusable(const Eigen::VectorXd& set_point) const;
  // The state right after switching the set point from `from` to `to`.
  ClosedLoopState switched(const ClosedLoopState& s, const Eigen::VectorXd& from, const Eigen::VectorXd& to) const;
  // Sound: admissible only if the state lies in the proven region of `set_point`.
  SetPointCheck check(const ClosedLoopState& s, const Eigen::VectorXd& set_point) const;
  // The state at rest at the arm configuration x_a: base at its equilibrium, integrator settled
  // (a^ = K_I^-1 g_a), the state the region's levels are for.
  ClosedLoopState rest(const Eigen::VectorXd& x_a) const;

  // The schedule from `from` (whose set point is `from_set_point`) to `target`.
  GovernedSchedule schedule(const MujocoModel& mujoco, const ClosedLoopState& from, const Eigen::VectorXd& from_set_point,
                            const Eigen::VectorXd& target, const GovernorOptions& options) const;

  const RegionResult& region() const { return region_; }
  const PidController& controller() const { return controller_; }

 private:
  // check() once x_d, the set point's proven base equilibrium (with the arm at the set point),
  // is known: a schedule proves its target's once, not at every decision.
  SetPointCheck check_at(const ClosedLoopState& s, const IntervalVectorX& x_d) const;

  const RobotModel& robot_;
  const RegionResult& region_;
  PidController controller_;
  double margin_ = 0;  // active_target_margin(region)
};

}  // namespace fbv
