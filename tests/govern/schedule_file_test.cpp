// The schedule files: JointTrajectory-shaped JSON (durations as whole seconds and nanoseconds,
// velocities 0, one point per set point) and CSV; an unknown extension is bad input naming the
// file, before anything is computed.
#include "fbv/govern/schedule_file.hpp"

#include <gtest/gtest.h>

#include "fbv/io/input_error.hpp"
#include "fbv/region/region_file.hpp"
#include "fbv/simulate/experiment.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

struct Fixture {
  RobotModel robot = load_robot_model(shipped_model("planar/model-pitch-1.4.yaml"));
  PidController controller =
      pid_controller(load_gains(shipped_model("planar/gains-paper-tuned.yaml"), robot), arm_start(robot));
  RegionResult region = RegionFile::read(source_dir() / "docs/figures/planar-certified/region.json");
  GovernedSchedule schedule() const {
    GovernedSchedule s;
    s.set_points = {{2.0, Eigen::Vector2d(0.0, 0.0), 0.0, 1e-20}, {2.25, Eigen::Vector2d(0.1, -0.2), 0.5, 9.5},
                    {3.000000001, Eigen::Vector2d(0.2, -0.4), 1.0, 10.0}};
    s.time_reached = 3.000000001;
    return s;
  }
};

TEST(ScheduleFile, JsonIsShapedAsAJointTrajectory) {
  const Fixture f;
  const ReferenceGovernor g(f.robot, f.region, f.controller, "region.json");
  const nlohmann::json j = schedule_json(f.robot, g, f.schedule(), {"m.yaml", "g.yaml", "r.json"});
  EXPECT_EQ(j.at("joint_names"), nlohmann::json::array({"q_A", "q_B"}));
  ASSERT_EQ(j.at("points").size(), 3u);
  const auto& last = j.at("points")[2];
  EXPECT_EQ(last.at("positions"), nlohmann::json::array({0.2, -0.4}));
  EXPECT_EQ(last.at("velocities"), nlohmann::json::array({0.0, 0.0}));
  // time from the first point, split as ROS durations are
  EXPECT_EQ(last.at("time_from_start").at("sec"), 1);
  EXPECT_EQ(last.at("time_from_start").at("nanosec"), 1);
  EXPECT_EQ(j.at("points")[1].at("time_from_start").at("nanosec"), 250'000'000);
  const auto& meta = j.at("fbverify");
  EXPECT_EQ(meta.at("reached"), true);
  EXPECT_EQ(meta.at("level"), f.region.sound.level);
  EXPECT_EQ(meta.at("points")[1].at("W_upper_bound"), 9.5);
  EXPECT_FALSE(meta.contains("refused"));
}

TEST(ScheduleFile, CsvHasOneRowPerSetPoint) {
  const Fixture f;
  const std::string csv = schedule_csv(f.robot, f.schedule());
  EXPECT_EQ(csv.rfind("t,q_A,q_B,fraction,W_upper_bound\n0,0,0,0,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
}

TEST(ScheduleFile, AnotherExtensionIsBadInputNamingTheFile) {
  try {
    require_schedule_file("traj.txt");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("traj.txt"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(".json"), std::string::npos);
  }
  EXPECT_NO_THROW(require_schedule_file(std::filesystem::temp_directory_path() / "traj.csv"));
}

}  // namespace
}  // namespace fbv::test
