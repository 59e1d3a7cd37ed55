// The closed loop of the paper in MuJoCo: the arm under the PID controller (6), written as the
// paper analyses it, (8)-(9), on a base held by the suspension (7) and the spring preload.
//
// Conventions (the paper's, Section II): x~ = x - x_d, so a joint below its target has x~ < 0,
//   tau_a = -K_P x~_a - K_D xd_a - K_I int_0^t x~_a dt                        (6)
// and the integral is carried by the adaptation state a^ (8):
//   da^/dt = -x~_a - xd_a / alpha,   tau_a = -(K_P - K_I/alpha) x~_a - K_D xd_a + K_I a^   (9)
// Integrating (8), K_I a^(t) = K_I a^(0) - K_I int x~_a - (K_I/alpha)(x~_a(t) - x~_a(0)): (9) is
// (6) plus the constant K_I (a^(0) + x~_a(0)/alpha). The paper's experiments start from
// a^(0) = 0 (Fig. 6), i.e. (6) with its integral started at -x~_a(0)/alpha, and that is what
// is simulated: at t = 0 the arm feels -(K_P - K_I/alpha) x~_a, not -K_P x~_a.
//
// The suspension (7) acts on the passive coordinates, measured from the preloaded rest position:
//   tau_p = -K_s(x_p) x_p - B_s(x_p) xd_p + w,
// with w the constant weight the preload cancels (RobotModel::cancelled_weight), so that the
// equilibria are those of (32), g_p,eff(x_p*, x_a) = -K_s(x_p*) x_p*, the paper's x~_p being
// x_p - x_p*. MuJoCo computes xdd = H^-1 (tau - C xd - g) with every force applied as a
// generalized force (qfrc_applied).
//
// Integrator: classical RK4 on the whole closed-loop state (x, xd, a^), the forces evaluated at
// every stage, so the controller is continuous-time as in the theorem (no zero-order hold).
// MuJoCo's own mj_step would hold qfrc_applied over the step and cannot integrate a^.
// The step: the fastest closed-loop mode is the damping of the lightest arm link, |eig(H^-1 B)|
// with B = diag(B_s, K_D), up to ~8900 1/s for the rover with the paper's gains (~5100 for the
// planar model; the maximum over 20000 states sampled in D). RK4 is stable for h |lambda| < 2.78
// (1 ms diverges on both models, 0.5 ms on the rover); 0.2 ms keeps h |lambda| <= 1.8 and the
// fast modes, which decay in well under 1 ms, decay in the simulation too. Accuracy is what
// `simulate --check-step` measures: halving the step changes the metrics by < 1%
// (docs/simulation.md).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "fbv/gains/gains.hpp"
#include "fbv/simulate/mujoco_model.hpp"

namespace fbv {

// (8)-(9) in double; gains are the midpoints of the gains file's enclosures.
struct PidController {
  Eigen::MatrixXd K_P, K_I, K_D;  // n_a x n_a
  double alpha = 1;
  Eigen::VectorXd target;  // x_a,d

  Eigen::VectorXd torque(const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a, const Eigen::VectorXd& a_hat) const;
  Eigen::VectorXd adaptation_rate(const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a) const;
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
};

// -K_s(x_p) x_p - B_s(x_p) xd_p + w on the passive coordinates (see above).
Eigen::VectorXd suspension_force(const RobotModel& robot, const Eigen::VectorXd& x_p, const Eigen::VectorXd& xd_p);

class ClosedLoop {
 public:
  ClosedLoop(const RobotModel& robot, const MujocoModel& mujoco, PidController controller);

  const PidController& controller() const { return controller_; }

  // d/dt (x, xd, a^) at a state (x, xd, a^ stacked).
  Eigen::VectorXd derivative(MujocoModel::Data& data, const Eigen::VectorXd& y) const;
  // The state after every step from `initial` (any state: rest, a sampled region point, ...);
  // stops early, after recording it, at the first state that is not finite.
  std::vector<ClosedLoopState> simulate(const ClosedLoopState& initial, const SimulationOptions& options) const;

 private:
  const RobotModel& robot_;
  const MujocoModel& mujoco_;
  PidController controller_;
};

}  // namespace fbv
