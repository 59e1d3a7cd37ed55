#include "fbv/simulate/closed_loop.hpp"

#include <cmath>
#include <span>

#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv {
namespace {

Eigen::MatrixXd midpoints(const IntervalMatrixX& m) {
  return m.unaryExpr([](const Interval& e) { return e.midpoint(); });
}

}  // namespace

Eigen::VectorXd PidController::torque(const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a, const Eigen::VectorXd& a_hat,
                                      const JointReference& reference) const {
  return -(K_P - K_I / alpha) * (x_a - reference.position) - K_D * (xd_a - reference.velocity) + K_I * a_hat;
}

Eigen::VectorXd PidController::adaptation_rate(const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a,
                                               const JointReference& reference) const {
  return -(x_a - reference.position) - (xd_a - reference.velocity) / alpha;
}

PidController pid_controller(const Gains& gains, const Eigen::VectorXd& target, double kd_factor) {
  if (!gains.alpha)
    throw InputError({gains.file.string()},
                     "no alpha: the simulated controller (8)-(9) needs one; add `alpha:` (e.g. the one "
                     "`fbverify --certify` chose) to the gains file");
  PidController c;
  c.K_P = midpoints(gains.K_P);
  c.K_I = midpoints(gains.K_I);
  c.K_D = kd_factor * midpoints(gains.K_D);
  c.alpha = gains.alpha->midpoint();
  c.target = target;
  return c;
}

Eigen::VectorXd suspension_force(const RobotModel& robot, const Eigen::VectorXd& x_p, const Eigen::VectorXd& xd_p) {
  Eigen::VectorXd force = -suspension_stiffness<double>(robot, x_p) * x_p - suspension_damping<double>(robot, x_p) * xd_p;
  for (std::size_t k = 0; k < robot.weight_cancelled.size(); ++k)
    force[robot.weight_cancelled[k]] += robot.cancelled_weight[k].midpoint();
  return force;
}

ClosedLoop::ClosedLoop(const RobotModel& robot, const MujocoModel& mujoco, PidController controller)
    : robot_(robot), mujoco_(mujoco), controller_(std::move(controller)) {}

Eigen::VectorXd ClosedLoop::derivative(MujocoModel::Data& data, const Eigen::VectorXd& y,
                                       const JointReference& reference) const {
  const int n = robot_.nq(), np = robot_.n_passive, na = robot_.n_active;
  const Eigen::VectorXd x = y.head(n), xd = y.segment(n, n), a_hat = y.tail(na);
  Eigen::VectorXd force(n);
  force.head(np) = suspension_force(robot_, x.head(np), xd.head(np));
  force.tail(na) = controller_.torque(x.tail(na), xd.tail(na), a_hat, reference);
  Eigen::VectorXd dy(y.size());
  dy.head(n) = xd;
  dy.segment(n, n) = mujoco_.acceleration(data, x, xd, force);
  dy.tail(na) = controller_.adaptation_rate(x.tail(na), xd.tail(na), reference);
  return dy;
}

std::vector<ClosedLoopState> ClosedLoop::simulate(const ClosedLoopState& initial, const SimulationOptions& options) const {
  const int n = robot_.nq(), na = robot_.n_active;
  const auto unpack = [&](double t, const Eigen::VectorXd& y) {
    return ClosedLoopState{t, y.head(n), y.segment(n, n), y.tail(na)};
  };
  Eigen::VectorXd y(2 * n + na);
  y << initial.x, initial.xd, initial.a_hat;
  const double h = options.time_step;
  const long steps = std::lround(options.duration / h);
  std::vector<ClosedLoopState> trajectory{unpack(initial.t, y)};
  trajectory.reserve(steps + 1);
  MujocoModel::Data data(mujoco_);
  const JointReference hold = controller_.hold();
  std::optional<PlannedReference> plan;  // while the planner is re-planning
  const long replan_steps = options.planner ? std::max(1L, std::lround(options.planner->replan_period / h)) : 0;
  const Eigen::VectorXd x_ref = options.planner ? mpc_reference_state(robot_, controller_.target) : Eigen::VectorXd();
  bool planning = options.planner.has_value();
  const auto reference = [&](double t) {
    if (!plan) return hold;
    const PlannedReference::Point p = plan->at(t);
    return JointReference{p.position, p.velocity};
  };
  for (long k = 1; k <= steps; ++k) {
    const double t = initial.t + (k - 1) * h;
    if (planning && (k - 1) % replan_steps == 0) {
      Eigen::VectorXd x = y.head(n), xd = y.segment(n, n);
      planning = !arrived(controller_.target, x.tail(na), xd.tail(na), *options.planner);
      if (plan && options.planner->arm_start == PlanStart::kReference) {
        const PlannedReference::Point p = plan->at(t);
        x.tail(na) = p.position;
        xd.tail(na) = p.velocity;
      }
      if (planning) plan = plan_reference(robot_, x_ref, t, x, xd, *options.planner);
      else plan.reset();
    }
    const Eigen::VectorXd k1 = derivative(data, y, reference(t));
    const Eigen::VectorXd k2 = derivative(data, y + h / 2 * k1, reference(t + h / 2));
    const Eigen::VectorXd k3 = derivative(data, y + h / 2 * k2, reference(t + h / 2));
    const Eigen::VectorXd k4 = derivative(data, y + h * k3, reference(t + h));
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    // t from the step count, not by accumulation: the same instants at every step size.
    trajectory.push_back(unpack(initial.t + k * h, y));
    if (!y.allFinite()) break;
  }
  return trajectory;
}

}  // namespace fbv
