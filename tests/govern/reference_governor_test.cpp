// The reference governor on the two certified regions docs/ ships (scripts/region-figures.sh):
// its test never admits a state whose W (V - V(x_d), in double) reaches the level, and its bound
// is above W (random states around random set points); the PID's integral is kept across a
// switch; schedules reach the target through admitted set points only, in MuJoCo too; set points
// the region cannot hold are refused with the reason.
#include "fbv/govern/reference_governor.hpp"

#include <gtest/gtest.h>

#include <random>

#include "fbv/govern/cross_check.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/region/region_file.hpp"
#include "fbv/simulate/experiment.hpp"
#include "fbv/simulate/mujoco_model.hpp"
#include "fbv/simulate/region_check.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

struct Certified {
  RobotModel robot;
  PidController controller;
  RegionResult region;
  Certified(const std::string& model, const std::string& gains, const std::string& region_folder)
      : robot(load_robot_model(shipped_model(model))),
        controller(pid_controller(load_gains(shipped_model(gains), robot), arm_start(robot))),
        region(RegionFile::read(source_dir() / "docs/figures" / region_folder / "region.json")) {}
};

const Certified& planar() {
  static const Certified c("planar/model-pitch-1.4.yaml", "planar/gains-paper-tuned.yaml", "planar-certified");
  return c;
}
const Certified& rover() {
  static const Certified c("rover/model-small-passive.yaml", "rover/gains-certified.yaml", "rover-certified");
  return c;
}

// A state around the rest state at `set_point`: every coordinate and velocity perturbed by up to
// `scale` times its own spread, the integrator by as much.
ClosedLoopState perturbed(const ReferenceGovernor& g, const Eigen::VectorXd& set_point, double scale, std::mt19937_64& rng) {
  ClosedLoopState s = g.rest(set_point);
  const auto u = [&] { return scale * (2 * unit_uniform(rng) - 1); };
  for (Eigen::Index i = 0; i < s.x.size(); ++i) s.x[i] += u(), s.xd[i] += 3 * u();
  for (Eigen::Index i = 0; i < s.a_hat.size(); ++i) s.a_hat[i] += u();
  return s;
}

void expect_admitted_states_inside(const Certified& c, const std::vector<double>& scales) {
  ASSERT_TRUE(c.region.guaranteed);
  const ReferenceGovernor g(c.robot, c.region, c.controller, "region.json");
  const double level = c.region.sound.level;
  std::mt19937_64 rng(7);
  int admitted = 0, refused = 0;
  for (const Eigen::VectorXd& set_point : governed_targets(c.robot, active_target_margin(c.region), 8, 3))
    for (double scale : scales)
      for (int k = 0; k < 20; ++k) {
        const ClosedLoopState s = perturbed(g, set_point, scale, rng);
        const SetPointCheck check = g.check(s, set_point);
        PidController at = c.controller;
        at.target = set_point;
        const double w = LyapunovFunction(c.robot, at)(s);
        if (check.admissible) {
          ++admitted;
          EXPECT_LT(w, level) << "an admitted state outside the level set";
          EXPECT_LT(check.bound, level);
        } else {
          ++refused;
          EXPECT_FALSE(check.why.empty());
        }
        if (std::isfinite(check.bound)) {
          EXPECT_GE(check.bound, w * (1 - 1e-12) - 1e-12) << "the bound is below W";
        }
      }
  // Both answers occur, so the assertions above were exercised on each side.
  EXPECT_GT(admitted, 20);
  EXPECT_GT(refused, 20);
}

TEST(ReferenceGovernor, AdmitsOnlyStatesInsideTheLevelSetPlanar) { expect_admitted_states_inside(planar(), {1e-3, 3e-2, 0.3}); }
TEST(ReferenceGovernor, AdmitsOnlyStatesInsideTheLevelSetRover) { expect_admitted_states_inside(rover(), {1e-5, 3e-4, 3e-3}); }

TEST(ReferenceGovernor, TheRestStateIsInsideItsOwnRegion) {
  for (const Certified* c : {&planar(), &rover()}) {
    const ReferenceGovernor g(c->robot, c->region, c->controller, "region.json");
    const Eigen::VectorXd start = arm_start(c->robot);
    const SetPointCheck check = g.check(g.rest(start), start);
    EXPECT_TRUE(check.admissible) << check.why;
    EXPECT_LT(check.bound, 1e-9 * c->region.sound.level);
  }
}

TEST(ReferenceGovernor, TheSwitchKeepsThePidIntegral) {
  // PID with its integral kept: only the proportional term sees the jump of the set point.
  const Certified& c = planar();
  const ReferenceGovernor g(c.robot, c.region, c.controller, "region.json");
  const Eigen::VectorXd r = arm_start(c.robot), r2 = r + Eigen::VectorXd::Constant(r.size(), 0.01);
  std::mt19937_64 rng(1);
  const ClosedLoopState s = perturbed(g, r, 0.01, rng), t = g.switched(s, r, r2);
  PidController before = c.controller, after = c.controller;
  before.target = r;
  after.target = r2;
  const int na = c.robot.n_active;
  const Eigen::VectorXd jump = after.torque(t.x.tail(na), t.xd.tail(na), t.a_hat, after.hold()) -
                               before.torque(s.x.tail(na), s.xd.tail(na), s.a_hat, before.hold());
  EXPECT_LT((jump - c.controller.K_P * (r2 - r)).norm(), 1e-9);
  EXPECT_EQ(t.x, s.x);
  EXPECT_EQ(t.xd, s.xd);
}

TEST(ReferenceGovernor, SetPointsTheRegionCannotHoldAreRefusedWithTheReason) {
  const Certified& c = rover();
  const ReferenceGovernor g(c.robot, c.region, c.controller, "region.json");
  Eigen::VectorXd near_limit = arm_start(c.robot);
  near_limit[1] = c.robot.coordinates[c.robot.n_passive + 1].range.upper() - active_target_margin(c.region) / 2;
  EXPECT_NE(g.unusable(near_limit).find("Joint_2"), std::string::npos) << g.unusable(near_limit);
  EXPECT_EQ(g.unusable(arm_start(c.robot)), "");
  const MujocoModel mujoco(c.robot);
  const GovernedSchedule s = g.schedule(mujoco, g.rest(arm_start(c.robot)), arm_start(c.robot), near_limit, {});
  EXPECT_FALSE(s.reached());
  EXPECT_EQ(s.refused.rfind("the target: ", 0), 0u) << s.refused;
}

TEST(ReferenceGovernor, AnUnprovenRegionGovernsNothing) {
  const Certified& c = planar();
  const RegionResult unproven = RegionFile::read(source_dir() / "tests/simulate/data/planar-pitch-1.4-region.json");
  ASSERT_FALSE(unproven.guaranteed);
  const ReferenceGovernor g(c.robot, unproven, c.controller, "region.json");
  const Eigen::VectorXd start = arm_start(c.robot);
  EXPECT_FALSE(g.check(g.rest(start), start).admissible);
  const MujocoModel mujoco(c.robot);
  const GovernedSchedule s = g.schedule(mujoco, g.rest(start), start, start, {});
  EXPECT_NE(s.refused.find("no proven region"), std::string::npos) << s.refused;
}

TEST(ReferenceGovernor, ARegionOfOtherGainsIsBadInputNamingItsFile) {
  const Certified& c = planar();
  PidController other = c.controller;
  other.alpha *= 2;
  try {
    const ReferenceGovernor g(c.robot, c.region, other, "the-region.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the-region.json"), std::string::npos) << e.what();
  }
}

TEST(ReferenceGovernor, TheScheduleReachesTheTargetThroughAdmittedSetPointsAndStaysInsideInMuJoCo) {
  const Certified& c = planar();
  const ReferenceGovernor g(c.robot, c.region, c.controller, "region.json");
  const Eigen::VectorXd start = arm_start(c.robot), target = start + Eigen::Vector2d(0.8, -0.6);
  CrossCheckOptions o;
  o.governor.settle_time = 1;
  o.step_duration = 1;
  o.replay_time_step = kDefaultTimeStep / 2;  // not the prediction's step
  const MujocoModel mujoco(c.robot);
  const MoveComparison m = compare_move(c.robot, mujoco, g, start, target, o);
  ASSERT_TRUE(m.schedule.reached()) << m.schedule.refused;
  EXPECT_EQ(m.schedule.start_set_point, start);
  EXPECT_EQ(m.schedule.set_points.front().t, 0.0);
  EXPECT_EQ(m.schedule.set_points.back().set_point, target);
  EXPECT_GT(m.schedule.set_points.size(), 2u);  // this move needs the governor
  double remaining = (target - start).norm(), t = -1;
  for (const GovernedSetPoint& p : m.schedule.set_points) {
    EXPECT_LT(p.bound, c.region.sound.level);
    EXPECT_GT(p.t, t);
    const double now = (target - p.set_point).norm();
    EXPECT_LE(now, remaining);  // towards the target, never back
    remaining = now, t = p.t;
  }
  EXPECT_LT(m.governed.max_w, 1.0);  // W / level at every replayed step
  EXPECT_FALSE(m.step_check.admissible);
  EXPECT_GT(m.step.w.front(), 1.0);  // the plain step starts outside the level set
}

}  // namespace
}  // namespace fbv::test
