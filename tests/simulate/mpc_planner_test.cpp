// The model-predictive planner (src/simulate/mpc_planner.cpp) and the PID's moving reference
// (src/simulate/closed_loop.cpp): a plan keeps its end conditions, the optimiser lowers J (63),
// plans are deterministic, a constant reference is the old controller bit for bit, and what the
// planner does to a planar move's base.
#include "fbv/simulate/mpc_planner.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <limits>

#include "fbv/simulate/experiment.hpp"
#include "simulate/planar_loop.hpp"

namespace fbv::test {
namespace {

// A move's first plan: from rest at arm_start towards a target 0.6 rad away on every joint.
struct FirstPlan {
  PlanarLoop loop;
  MpcOptions options;
  Eigen::VectorXd target = arm_start(loop.robot) + Eigen::VectorXd::Constant(loop.robot.n_active, 0.6);
  ClosedLoopState rest = rest_state(loop.robot, arm_start(loop.robot));
  Eigen::VectorXd x_ref = mpc_reference_state(loop.robot, target);
  PlannedReference plan() const { return plan_reference(loop.robot, x_ref, 0.0, rest.x, rest.xd, options); }
  double cost(const PlannedReference& p) const { return planned_cost(loop.robot, x_ref, rest.x, rest.xd, p, options); }
};

TEST(MpcPlanner, PlanStartsAtTheMeasuredStateAndEndsAtTheTargetAtRest) {
  const FirstPlan f;
  ClosedLoopState moving = f.rest;
  moving.xd.tail(f.loop.robot.n_active).setConstant(0.3);
  PlannedReference p = plan_reference(f.loop.robot, f.x_ref, 1.5, moving.x, moving.xd, f.options);
  ASSERT_GT(p.shape.norm(), 0.0);  // the optimiser moved away from the cubic
  const auto start = p.at(1.5), end = p.at(1.5 + f.options.horizon), after = p.at(9.0);
  const int na = f.loop.robot.n_active;
  EXPECT_LT((start.position - moving.x.tail(na)).norm(), 1e-12);
  EXPECT_LT((start.velocity - moving.xd.tail(na)).norm(), 1e-12);
  EXPECT_LT((end.position - f.target).norm(), 1e-12);
  EXPECT_LT(end.velocity.norm(), 1e-12);
  EXPECT_EQ(after.position, f.target);
  EXPECT_EQ(after.velocity.norm(), 0.0);
}

// The velocity and acceleration are the position's derivatives (central differences).
TEST(MpcPlanner, PlanRatesAreTheDerivativesOfItsPosition) {
  const FirstPlan f;
  const PlannedReference p = f.plan();
  const double d = 1e-6;
  for (const double t : {0.03, 0.1, 0.17}) {
    const auto before = p.at(t - d), here = p.at(t), after = p.at(t + d);
    EXPECT_LT((here.velocity - (after.position - before.position) / (2 * d)).norm(), 1e-6 * (1 + here.velocity.norm()));
    EXPECT_LT((here.acceleration - (after.velocity - before.velocity) / (2 * d)).norm(),
              1e-5 * (1 + here.acceleration.norm()));
  }
}

// The raw step has no finite J under perfect tracking (an infinite acceleration); the planner's
// starting point, the cubic from the state to the target, does.
TEST(MpcPlanner, OptimumCostsLessThanTheCubicItStartsFrom) {
  const FirstPlan f;
  const PlannedReference optimum = f.plan();
  PlannedReference cubic = optimum;
  cubic.shape.setZero();
  EXPECT_LT(f.cost(optimum), 0.99 * f.cost(cubic));
}

TEST(MpcPlanner, IsDeterministic) {
  const FirstPlan f;
  EXPECT_EQ(f.plan().shape, f.plan().shape);
}

// With the target at rest as reference the extended controller is (8)-(9) with a constant
// target, bit for bit.
TEST(MpcPlanner, HeldTargetIsTheConstantTargetControllerBitForBit) {
  const PlanarLoop loop;
  const PidController& c = loop.controller;
  const int na = loop.robot.n_active;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd x = Eigen::VectorXd::Random(na), xd = Eigen::VectorXd::Random(na),
                          a = Eigen::VectorXd::Random(na);
    const Eigen::VectorXd torque = -(c.K_P - c.K_I / c.alpha) * (x - c.target) - c.K_D * xd + c.K_I * a;
    const Eigen::VectorXd rate = -(x - c.target) - xd / c.alpha;
    EXPECT_EQ(c.torque(x, xd, a, c.hold()), torque);
    EXPECT_EQ(c.adaptation_rate(x, xd, c.hold()), rate);
  }
}

// One planar move with and without the planner, scored against the same target.
struct PlanarMove {
  PlanarLoop loop;
  MujocoModel mujoco{loop.robot};
  std::vector<Scenario> scenarios = step_scenarios(loop.robot, loop.controller, 1, 3);
  ScenarioResult run(std::optional<MpcOptions> planner) const {
    SimulationOptions options;
    options.duration = 15;
    options.planner = planner;
    return run_scenarios(loop.robot, mujoco, loop.controller, scenarios, options).front();
  }
};

TEST(MpcPlanner, PlannedMoveReachesTheTargetAndItsBaseSettlesSooner) {
  const PlanarMove m;
  const ScenarioResult step = m.run(std::nullopt), planned = m.run(MpcOptions{});
  ASSERT_FALSE(planned.diverged);
  for (const auto& joint : planned.joints) EXPECT_TRUE(joint.settling_time);
  ASSERT_TRUE(planned.base_settling_time);
  // A base that has not settled by the end of the run settles later than any time in it.
  EXPECT_LT(*planned.base_settling_time, step.base_settling_time.value_or(std::numeric_limits<double>::infinity()));
  std::cout << "base settling: planner " << *planned.base_settling_time << " s, step "
            << (step.base_settling_time ? std::to_string(*step.base_settling_time) + " s" : "not within the run") << "\n";
}

}  // namespace
}  // namespace fbv::test
