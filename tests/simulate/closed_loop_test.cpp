// The closed loop in MuJoCo: the suspension, preload and controller forces are the paper's,
// the base starts at its equilibrium, and the integrator conserves energy when it should. (MuJoCo's H and C(x,xd)xd + g equal fbverify's at
// random states: tests/model/mujoco_oracle_test.cpp; the metrics' step convergence:
// tests/cli/simulate_cli_test.cpp.)
#include "fbv/simulate/closed_loop.hpp"

#include <gtest/gtest.h>

#include <array>

#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/gains/gains.hpp"
#include "fbv/simulate/mjcf_export.hpp"
#include "fbv/simulate/experiment.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

PidController zero_gains(const RobotModel& robot) {
  const int na = robot.n_active;
  return {Eigen::MatrixXd::Zero(na, na), Eigen::MatrixXd::Zero(na, na), Eigen::MatrixXd::Zero(na, na), 1.0,
          Eigen::VectorXd::Zero(na)};
}

PidController paper_gains(const RobotModel& robot, const std::string& gains_file, const Eigen::VectorXd& target) {
  return pid_controller(load_gains(shipped_model(gains_file), robot), target);
}

// Potential of the spring force -K_s(x_p) x_p, which is conservative when K_s is diagonal with
// K_ii depending on x_i only (the planar model): the line integral from 0, by 5-point
// Gauss-Legendre, exact for the planar model's polynomial K_s (degree 5 along the line).
double spring_potential(const RobotModel& robot, const Eigen::VectorXd& x_p) {
  constexpr std::array<double, 5> nodes{0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                        0.9061798459386640};
  constexpr std::array<double, 5> weights{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                          0.2369268850561891, 0.2369268850561891};
  double u = 0;
  for (int k = 0; k < 5; ++k) {
    const double s = (nodes[k] + 1) / 2;  // on [0, 1]
    const Eigen::VectorXd at = s * x_p;
    u += weights[k] / 2 * (suspension_stiffness<double>(robot, at) * at).dot(x_p);
  }
  return u;
}

// Without gains and damping the energy (MuJoCo's kinetic and gravitational, plus the springs'
// and the preload's potentials) is conserved up to RK4's error, which falls as h^4: a force that
// is not what the energy assumes (a wrong sign, a missing preload) would drift at every step.
TEST(ClosedLoop, PassivePlanarSystemConservesEnergy) {
  RobotModel robot = load_robot_model(shipped_model("planar/model.yaml"));
  std::vector<std::string> passive;
  for (int i = 0; i < robot.n_passive; ++i) passive.push_back(robot.coordinates[i].name);
  for (auto& entry : robot.suspension.damping) entry = Expression::parse("0", passive, {}, {});
  const MujocoModel mujoco(robot);
  const ClosedLoop loop(robot, mujoco, zero_gains(robot));
  MujocoModel::Data data(mujoco);
  const auto energy = [&](const ClosedLoopState& s) {
    const Eigen::VectorXd x_p = s.x.head(robot.n_passive);
    double preload = 0;  // the constant force w on x_p has potential -w x_p
    for (std::size_t k = 0; k < robot.weight_cancelled.size(); ++k)
      preload -= robot.cancelled_weight[k].midpoint() * x_p[robot.weight_cancelled[k]];
    return mujoco.mechanical_energy(data, s.x, s.xd) + spring_potential(robot, x_p) + preload;
  };
  // The arm falls from near horizontal and swings as a double pendulum on the springs; nothing
  // is stiff without gains and damping, so millisecond steps resolve it.
  ClosedLoopState start = rest_state(robot, Eigen::Vector2d(0.4, -0.8));
  start.xd << 0.2, 0.1, 1.0, -1.5;
  const auto drift_at = [&](double time_step) {
    SimulationOptions options;
    options.time_step = time_step;
    options.duration = 10;
    const auto trajectory = loop.simulate(start, options);
    EXPECT_EQ(trajectory.size(), static_cast<std::size_t>(std::lround(10 / time_step)) + 1);
    double drift = 0, kinetic = 0;
    for (const auto& s : trajectory) {
      drift = std::max(drift, std::fabs(energy(s) - energy(start)));
      const auto [H, bias] = mujoco.mass_matrix_and_bias(data, s.x, s.xd);
      kinetic = std::max(kinetic, 0.5 * s.xd.dot(H * s.xd));
    }
    return std::pair{drift, kinetic};
  };
  const auto [coarse, kinetic] = drift_at(1e-3);
  const auto [fine, unused] = drift_at(5e-4);
  report_worst("planar energy drift over 10 s, 1 ms step (J)", coarse);
  report_worst("planar energy drift over 10 s, 0.5 ms step (J)", fine);
  EXPECT_GT(kinetic, 10.0);  // the system really moved: tens of joules exchanged
  EXPECT_LT(coarse, 1e-4 * kinetic);
  EXPECT_GT(coarse / fine, 8.0);  // ~16 for a fourth-order method
}

// At rest_state with the arm held by exactly its weight, nothing accelerates: the Newton
// equilibrium, the preload's sign and MuJoCo's gravity agree.
TEST(ClosedLoop, BaseStartsAtItsEquilibrium) {
  for (const char* name : {"planar/model.yaml", "rover/model.yaml"}) {
    const RobotModel robot = load_robot_model(shipped_model(name));
    const MujocoModel mujoco(robot);
    MujocoModel::Data data(mujoco);
    StateSampler sampler(robot, 3);
    for (int k = 0; k < 20; ++k) {
      const ClosedLoopState s = rest_state(robot, sampler.state().tail(robot.n_active));
      const auto [H, bias] = mujoco.mass_matrix_and_bias(data, s.x, s.xd);
      Eigen::VectorXd force = bias;  // holds the arm
      force.head(robot.n_passive) = suspension_force(robot, s.x.head(robot.n_passive), s.xd.head(robot.n_passive));
      // The MJCF's massless bodies carry kMjcfMinimumMass each, whose weight (2e-8 N for the
      // rover's two virtual bodies) the preload of the model does not cancel.
      EXPECT_LT((force - bias).norm(), 1e-7) << name << " at " << s.x.transpose();
      EXPECT_LT(mujoco.acceleration(data, s.x, s.xd, force).norm(), 1e-7) << name;
    }
  }
}

// (9) with a^(0) = 0 is (6) with its integral started at -x~_a(0)/alpha (docs/simulation.md).
TEST(ClosedLoop, AdaptiveFormIsThePidWithItsIntegralStartedAtMinusErrorOverAlpha) {
  const RobotModel robot = load_robot_model(shipped_model("planar/model.yaml"));
  const MujocoModel mujoco(robot);
  const ClosedLoop loop(robot, mujoco, paper_gains(robot, "planar/gains-paper.yaml", Eigen::Vector2d(1.0, -0.5)));
  const PidController& c = loop.controller();
  SimulationOptions options;
  options.duration = 1;
  const auto trajectory = loop.simulate(rest_state(robot, Eigen::Vector2d(0, 0)), options);
  const auto error = [&](const ClosedLoopState& s) -> Eigen::VectorXd { return s.x.tail(robot.n_active) - c.target; };
  Eigen::VectorXd integral = -error(trajectory.front()) / c.alpha;
  double worst = 0, scale = 0;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const auto& s = trajectory[k];
    if (k > 0) integral += 0.5 * (s.t - trajectory[k - 1].t) * (error(s) + error(trajectory[k - 1]));
    const Eigen::VectorXd pid = -c.K_P * error(s) - c.K_D * s.xd.tail(robot.n_active) - c.K_I * integral;  // (6)
    const Eigen::VectorXd adaptive = c.torque(s.x.tail(robot.n_active), s.xd.tail(robot.n_active), s.a_hat, c.hold());
    worst = std::max(worst, (pid - adaptive).norm());
    scale = std::max(scale, pid.norm());
  }
  report_worst("(6) vs (9) torque (N m)", worst);
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst, 1e-5 * scale);
}

}  // namespace
}  // namespace fbv::test
