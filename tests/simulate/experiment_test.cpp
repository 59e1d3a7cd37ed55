// The step experiment's per-move means, its step-convergence rule and its domain test
// (src/simulate/experiment.cpp).
#include "fbv/simulate/experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "simulate/planar_loop.hpp"

namespace fbv {
namespace {

ScenarioResult move_of(std::vector<StepResponse> joints) {
  ScenarioResult m;
  m.joints = std::move(joints);
  return m;
}

TEST(MoveMeans, AreTheMeansOverTheMovesJoints) {
  const MoveMeans m = move_means(move_of({{0.1, 2.0, 5.0}, {0.3, 4.0, 15.0}}));
  EXPECT_DOUBLE_EQ(m.rms_error, 0.2);
  EXPECT_DOUBLE_EQ(m.settling_time, 3.0);
  EXPECT_DOUBLE_EQ(m.overshoot_percent, 10.0);
}

TEST(MoveMeans, SettlingIsUndefinedWhenOneJointDidNotSettle) {
  const MoveMeans m = move_means(move_of({{0.1, 2.0, 5.0}, {0.3, std::nullopt, 15.0}}));
  EXPECT_TRUE(std::isnan(m.settling_time));
  EXPECT_DOUBLE_EQ(m.rms_error, 0.2);
  EXPECT_TRUE(std::isnan(move_means(move_of({})).rms_error));
}

TEST(MetricChange, ConvergesBelowTheTolerance) {
  EXPECT_TRUE((MetricChange{"RMS error", 1.0, 1.0, 0.5 * kStepConvergenceTolerance}).converged());
  EXPECT_FALSE((MetricChange{"RMS error", 1.0, 1.0, kStepConvergenceTolerance}).converged());
}

// A continuous joint's range is one period: a move that swings q_A through pi stays in D; the
// base's pitch past its range does not.
TEST(LeftDomain, CountsTheBaseLeavingItsRangeNotAContinuousJointPassingPi) {
  const test::PlanarLoop loop;
  const int np = loop.robot.n_passive;
  Scenario swing{Eigen::Vector2d(2.5, 0.5), rest_state(loop.robot, Eigen::Vector2d(3.0, 0.0))};
  swing.initial.xd[np] = 20.0;  // rad/s: past pi within the first 10 ms
  Scenario tilted = swing;
  tilted.initial.xd[np] = 0.0;
  const int pitch = 1;
  ASSERT_EQ(loop.robot.coordinates[pitch].name, "q_R");
  tilted.initial.x[pitch] = loop.robot.coordinates[pitch].range.upper() + 0.05;
  const auto results = run_scenarios(loop.robot, MujocoModel(loop.robot), loop.controller, {swing, tilted},
                                     {.time_step = 2e-4, .duration = 0.05}, 1);
  double largest = 0;
  for (const auto& s : results[0].trajectory) largest = std::fmax(largest, s.x[np]);
  ASSERT_GT(largest, M_PI);
  EXPECT_FALSE(results[0].left_domain);
  EXPECT_TRUE(results[1].left_domain);
}

}  // namespace
}  // namespace fbv
