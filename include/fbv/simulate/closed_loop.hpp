// The closed loop of the paper in MuJoCo: the arm under the PID controller (6), written as the
// paper analyses it, (8)-(9), on a base held by the suspension (7) and the spring preload.
// Classical RK4 on the whole closed-loop state (x, xd, a^), the forces evaluated at every stage,
// so the controller is continuous-time as in the theorem. The PID tracks its constant target, or,
// with SimulationOptions::planner, the model-predictive planner's x_a,d(t) (mpc_planner.hpp). The paper's conventions (x~ = x - x_d,
// a^(0) = 0), the suspension's rest position and why RK4 at 0.2 ms: docs/simulation.md, "What
// is simulated".
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "fbv/gains/gains.hpp"
#include "fbv/simulate/mpc_planner.hpp"
#include "fbv/simulate/mujoco_model.hpp"

namespace fbv {

// What the PID tracks at an instant: x_a,d and its rate (zero for a constant target).
struct JointReference {
  Eigen::VectorXd position, velocity;  // n_a
};

// (8)-(9) in double; gains are the midpoints of the gains file's enclosures. With a moving
// reference the errors are x~_a = x_a - x_a,d and its rate xd_a - xd_a,d; the target at rest
// (hold()) gives exactly the constant-target controller.
struct PidController {
  Eigen::MatrixXd K_P, K_I, K_D;  // n_a x n_a
  double alpha = 1;
  Eigen::VectorXd target;  // the final x_a,d

  JointReference hold() const { return {target, Eigen::VectorXd::Zero(target.size())}; }
  Eigen::VectorXd torque(const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a, const Eigen::VectorXd& a_hat,
                         const JointReference& reference) const;
  Eigen::VectorXd adaptation_rate(const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a,
                                  const JointReference& reference) const;
};

// The controller of a gains file with K_D scaled by kd_factor (the paper's "not tuned" case is
// 0.074). Throws InputError if the file gives no alpha: (8)-(9) need one.
PidController pid_controller(const Gains& gains, const Eigen::VectorXd& target, double kd_factor = 1.0);

struct ClosedLoopState {
  double t = 0;
  Eigen::VectorXd x, xd, a_hat;  // n, n, n_a
};

inline constexpr double kDefaultTimeStep = 2e-4;  // s

struct SimulationOptions {
  double time_step = kDefaultTimeStep;
  double duration = 10;  // s
  // Set: x_a,d(t) from the model-predictive planner, re-planned every replan_period from the
  // measured base (and the arm as MpcOptions::arm_start says) until the arm has arrived, then the
  // controller's target held.
  std::optional<MpcOptions> planner;
};

// -K_s(x_p) x_p - B_s(x_p) xd_p + w on the passive coordinates, measured from the preloaded
// rest position; w is the weight the preload cancels (RobotModel::cancelled_weight).
Eigen::VectorXd suspension_force(const RobotModel& robot, const Eigen::VectorXd& x_p, const Eigen::VectorXd& xd_p);

class ClosedLoop {
 public:
  ClosedLoop(const RobotModel& robot, const MujocoModel& mujoco, PidController controller);

  const PidController& controller() const { return controller_; }

  // d/dt (x, xd, a^) at a state (x, xd, a^ stacked), the PID tracking `reference`.
  Eigen::VectorXd derivative(MujocoModel::Data& data, const Eigen::VectorXd& y, const JointReference& reference) const;
  // The state after every step from `initial` (any state: rest, a sampled region point, ...);
  // stops early, after recording it, at the first state that is not finite.
  std::vector<ClosedLoopState> simulate(const ClosedLoopState& initial, const SimulationOptions& options) const;

 private:
  const RobotModel& robot_;
  const MujocoModel& mujoco_;
  PidController controller_;
};

}  // namespace fbv
