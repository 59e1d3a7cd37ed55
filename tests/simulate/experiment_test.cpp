// The step experiment's per-move means and its step-convergence rule (src/simulate/experiment.cpp).
#include "fbv/simulate/experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace fbv
