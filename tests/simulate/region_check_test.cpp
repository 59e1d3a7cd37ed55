// The region-of-attraction cross-check: V (15) against an evaluation through MuJoCo's energies,
// the V(t) checker on synthetic series, the sampler's states lying in the region, and short
// closed-loop runs (V never exceeds V(0) near the equilibrium of the planar model; a
// destabilised plant is reported).
#include "fbv/simulate/region_check.hpp"

#include <gtest/gtest.h>

#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/gains/gains.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/region/region_file.hpp"
#include "fbv/simulate/experiment.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

struct Planar {
  RobotModel robot = load_robot_model(shipped_model("planar/model-pitch-1.4.yaml"));
  PidController controller = pid_controller(load_gains(shipped_model("planar/gains-paper-tuned.yaml"), robot),
                                            Eigen::Vector2d(0.3, -0.7));
};

// The region of these gains, not guaranteed at this budget (lambda_min(H) is not proven positive):
// `fbverify region models/planar/gains-paper-tuned.yaml --model models/planar/model-pitch-1.4.yaml
// --time-limit 0 --max-boxes 4000 --out DIR` wrote it.
RegionResult planar_region() {
  return RegionFile::read(source_dir() / "tests/simulate/data/planar-pitch-1.4-region.json");
}

// V - V(x_d) from MuJoCo's kinetic and potential energies: 1/2 v^T H v = E(x, v) - E(x, 0),
// P_g(x) - P_g(x_d) = E(x, 0) - E(x_d, 0) minus the preload's w^T (x - x_d), g(x_d) MuJoCo's
// bias at rest with the cancelled weight removed. Shares with LyapunovFunction only the model
// file's K_s and B_s and the gains.
double lyapunov_through_mujoco(const RobotModel& robot, const MujocoModel& mujoco, const PidController& c,
                               const Eigen::VectorXd& x_d, const ClosedLoopState& s) {
  MujocoModel::Data data(mujoco);
  const int n = robot.nq(), np = robot.n_passive;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n), x_tilde = s.x - x_d;
  const auto kinetic = [&](const Eigen::VectorXd& v) {
    return mujoco.mechanical_energy(data, s.x, v) - mujoco.mechanical_energy(data, s.x, zero);
  };
  Eigen::VectorXd g_d = mujoco.mass_matrix_and_bias(data, x_d, zero).second;
  double potential = mujoco.mechanical_energy(data, s.x, zero) - mujoco.mechanical_energy(data, x_d, zero);
  for (std::size_t k = 0; k < robot.weight_cancelled.size(); ++k) {
    const int i = robot.weight_cancelled[k];
    potential -= robot.cancelled_weight[k].midpoint() * x_tilde[i];
    g_d[i] -= robot.cancelled_weight[k].midpoint();
  }
  const Eigen::VectorXd x_p = s.x.head(np), xt_p = x_tilde.head(np), xt_a = x_tilde.tail(robot.n_active);
  const Eigen::VectorXd a_tilde = s.a_hat - c.K_I.inverse() * g_d.tail(robot.n_active);
  const double a = c.alpha;
  return kinetic(s.xd + a * x_tilde) - a * a * kinetic(x_tilde) + potential - x_tilde.dot(g_d) +
         0.5 * xt_p.dot(suspension_stiffness<double>(robot, x_p) * xt_p) + 0.5 * xt_a.dot((c.K_P - c.K_I / a) * xt_a) +
         0.5 * a * (xt_p.dot(suspension_damping<double>(robot, x_p) * xt_p) + xt_a.dot(c.K_D * xt_a)) +
         0.5 * a * a_tilde.dot(c.K_I * a_tilde);
}

TEST(LyapunovFunction, EqualsAnEvaluationThroughMujocosEnergies) {
  for (const char* model : {"planar/model-pitch-1.4.yaml", "rover/model-small-passive.yaml"}) {
    const RobotModel robot = load_robot_model(shipped_model(model));
    const std::string gains = std::string(model).starts_with("planar") ? "planar/gains-paper-tuned.yaml"
                                                                        : "rover/gains-certified.yaml";
    const PidController c = pid_controller(load_gains(shipped_model(gains), robot), arm_start(robot));
    const LyapunovFunction v(robot, c);
    const MujocoModel mujoco(robot);
    // At the equilibrium with a~ = 0, V - V(x_d) is 0.
    const ClosedLoopState rest{0, v.equilibrium(), Eigen::VectorXd::Zero(robot.nq()), v.integral_equilibrium()};
    EXPECT_NEAR(v(rest), 0.0, 1e-10) << model;
    StateSampler sampler(robot, 7);
    double worst = 0;
    for (int k = 0; k < 20; ++k) {
      ClosedLoopState s{0, sampler.state(), sampler.velocity(1.0), sampler.velocity(0.5).tail(robot.n_active)};
      const double expected = lyapunov_through_mujoco(robot, mujoco, c, v.equilibrium(), s);
      EXPECT_NEAR(v(s), expected, 1e-9 * (1 + std::fabs(expected))) << model << " at " << s.x.transpose();
      worst = std::max(worst, std::fabs(v(s) - expected) / (1 + std::fabs(expected)));
    }
    report_worst(std::string("V (15) vs MuJoCo's energies, relative, ") + model, worst);
  }
}

TEST(CheckLyapunov, FlagsAnIncreaseBeyondTheToleranceOnly) {
  const std::vector<double> t{0, 1, 2, 3, 4};
  const LyapunovCheck decreasing = check_lyapunov(t, std::vector<double>{1.0, 0.8, 0.5, 0.2, 0.1});
  EXPECT_TRUE(decreasing.ok);
  EXPECT_DOUBLE_EQ(decreasing.max_after_start, 0.8);
  EXPECT_DOUBLE_EQ(decreasing.relative_increase, -0.2);
  EXPECT_DOUBLE_EQ(decreasing.final, 0.1);
  EXPECT_LT(decreasing.max_step_increase, 0.0);
  // V comes back above V(0) at t = 3: a counterexample, even though it ends below.
  const LyapunovCheck bump = check_lyapunov(t, std::vector<double>{1.0, 0.8, 0.9, 1.01, 0.1});
  EXPECT_FALSE(bump.ok);
  EXPECT_DOUBLE_EQ(bump.time_of_max, 3.0);
  EXPECT_NEAR(bump.relative_increase, 0.01, 1e-12);
  EXPECT_NEAR(bump.max_step_increase, 0.11, 1e-12);
  // Within the integrator's tolerance (relative 1e-6): no counterexample; just beyond: one.
  EXPECT_TRUE(check_lyapunov(t, std::vector<double>{1.0, 0.5, 1.0 + 0.5e-6, 0.5, 0.1}).ok);
  EXPECT_FALSE(check_lyapunov(t, std::vector<double>{1.0, 0.5, 1.0 + 2e-6, 0.5, 0.1}).ok);
  // Non-finite (a diverged run) is never ok.
  EXPECT_FALSE(check_lyapunov(t, std::vector<double>{1.0, 0.5, std::nan(""), 0.5, 0.1}).ok);
  EXPECT_THROW(check_lyapunov(t, std::vector<double>{1.0}), std::invalid_argument);
}

TEST(SampleRegion, StatesLieInTheSublevelSetOnTheirSliceAndAreReproducible) {
  const Planar p;
  const LyapunovFunction v(p.robot, p.controller);
  const RegionResult region = planar_region();
  ASSERT_FALSE(region.guaranteed);
  EXPECT_FALSE(sampling_region(region).proven);
  const SamplingRegion at = sampling_region(region, 0.5);
  EXPECT_FALSE(at.proven);  // above the (zero) sound level
  const auto samples = sample_region(p.robot, at, v, 40, 3);
  ASSERT_EQ(samples.size(), 40u);
  const int np = p.robot.n_passive, na = p.robot.n_active;
  double largest_position = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ClosedLoopState& s = samples[k].initial;
    const Eigen::VectorXd x_tilde = s.x - v.equilibrium();
    EXPECT_EQ(samples[k].slice, k < 20 ? Slice::kActiveRest : Slice::kPassiveRest);
    EXPECT_TRUE(inside_region(at.region, x_tilde, s.xd)) << k;
    EXPECT_EQ(s.a_hat, v.integral_equilibrium());  // a~(0) = 0
    // The slice's other half is at rest at the equilibrium.
    const bool active_rest = samples[k].slice == Slice::kActiveRest;
    const int rest_from = active_rest ? np : 0, rest_size = active_rest ? na : np;
    EXPECT_EQ(x_tilde.segment(rest_from, rest_size).norm(), 0.0) << k;
    EXPECT_EQ(s.xd.segment(rest_from, rest_size).norm(), 0.0) << k;
    largest_position = std::max(largest_position, x_tilde.norm());
  }
  // The samples fill the set rather than hug the origin: xi_sound >= (q + h alpha^2)/2 ||x~||^2.
  const double radius = std::sqrt(2 * 0.5 / (region.xi_sound.q + region.xi_sound.h * std::pow(region.xi_sound.alpha, 2)));
  EXPECT_GT(largest_position, 0.5 * radius);
  EXPECT_LT(largest_position, radius);
  const auto again = sample_region(p.robot, at, v, 40, 3);
  for (std::size_t k = 0; k < samples.size(); ++k) EXPECT_EQ(again[k].initial.xd, samples[k].initial.xd);
  EXPECT_NE(sample_region(p.robot, at, v, 40, 4)[0].initial.xd, samples[0].initial.xd);
  // The region's own level (0): no room, said so.
  EXPECT_THROW(sample_region(p.robot, sampling_region(region), v, 2, 3), InputError);
}

RegionCheckOptions short_run() {
  RegionCheckOptions o;
  o.simulation.duration = 3;
  o.convergence.fraction = 0.1;  // 3 s: the slow integral mode has not finished
  return o;
}

TEST(CheckRegionSamples, VNeverExceedsItsStartNearThePlanarEquilibrium) {
  const Planar p;
  const LyapunovFunction v(p.robot, p.controller);
  const MujocoModel mujoco(p.robot);
  const auto samples = sample_region(p.robot, sampling_region(planar_region(), 1e-2), v, 4, 1);
  const auto results = check_region_samples(p.robot, mujoco, p.controller, v, samples, short_run());
  ASSERT_EQ(results.size(), 4u);
  for (const auto& r : results) {
    EXPECT_FALSE(r.counterexample()) << to_string(r.sample.slice) << " from " << r.sample.initial.x.transpose();
    EXPECT_GT(r.lyapunov.initial, 0.0);
    EXPECT_LT(r.lyapunov.relative_increase, 0.0);  // V never returns to V(0)
    EXPECT_LT(r.lyapunov.final, 0.1 * r.lyapunov.initial);
    EXPECT_EQ(r.sample.initial.x, samples[&r - results.data()].initial.x);
  }
}

// With K_D negative (a small fraction of it, so that the run stays finite) the arm is pumped
// instead of damped: V grows, and every such trajectory is reported as a counterexample.
TEST(CheckRegionSamples, AnUndampedPlantIsACounterexample) {
  const Planar p;
  const LyapunovFunction v(p.robot, p.controller);
  const MujocoModel mujoco(p.robot);
  // The passive-rest sample: the arm starts moving, so the pumping shows at once.
  const std::vector<RegionSample> samples{sample_region(p.robot, sampling_region(planar_region(), 1e-2), v, 2, 1)[1]};
  PidController pumping = p.controller;
  pumping.K_D *= -0.02;
  RegionCheckOptions o = short_run();
  o.simulation.duration = 0.3;
  const auto results = check_region_samples(p.robot, mujoco, pumping, v, samples, o);
  ASSERT_EQ(results.size(), 1u);
  for (const auto& r : results) {
    EXPECT_TRUE(r.counterexample());
    EXPECT_FALSE(r.lyapunov.ok);
    EXPECT_FALSE(r.diverged);
    EXPECT_GT(r.lyapunov.relative_increase, 1.0);
  }
}

}  // namespace
}  // namespace fbv::test
