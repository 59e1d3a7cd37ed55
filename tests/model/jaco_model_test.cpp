// The shipped Jaco 2 on the rover (models/jaco-on-rover): the vendor's URDF as delivered (its
// xmlns:xacro declaration, massless frame links and a finger tree), mounted on the rover's
// chassis by `base:` and `mount:`, loads with the one warning that file deserves; the rover's
// chassis carries the arm; the variant has joints 1-3 active.
#include <gtest/gtest.h>

#include "fbv/conditions/certificate.hpp"
#include "test_models.hpp"

namespace fbv::test {
namespace {

// The file's digest as its source README gives it: the model ships the URDF unmodified.
TEST(JacoModel, ShipsTheUrdfAsDelivered) {
  EXPECT_EQ(sha256_of_file(shipped_model("jaco-on-rover/kinova-jaco2-j2n6s300.urdf")),
            "53e7584847ccf0ab748eb5ba0d31b880ddd04451e676fd1099c684b98e0c4f74");
}

TEST(JacoModel, LoadsOnTheRoversChassisWithTheMasslessFrameLinksWarned) {
  for (const char* file : {"jaco-on-rover/model.yaml", "jaco-on-rover/model-3-joints.yaml"}) {
    SCOPED_TRACE(file);
    const RobotModel robot = load_robot_model(shipped_model(file));
    EXPECT_EQ(robot.n_passive, 3);
    ASSERT_TRUE(robot.base);
    EXPECT_TRUE(robot.base->mass.contains(24.5));
    // The chassis (24.5 kg) and the Jaco's links (4.02584 kg, fingers included).
    EXPECT_NEAR(robot.total_mass.midpoint(), 24.5 + 4.02584, 1e-9);
    ASSERT_EQ(robot.warnings.size(), 1u);
    const std::string warning = robot.warnings[0].text();
    EXPECT_NE(warning.find("moving links without <inertial>: 'base' (line 44), 'j2n6s300_end_effector' (line 342)"),
              std::string::npos)
        << warning;
  }
  EXPECT_EQ(load_robot_model(shipped_model("jaco-on-rover/model.yaml")).n_active, 6);
  const RobotModel three = load_robot_model(shipped_model("jaco-on-rover/model-3-joints.yaml"));
  EXPECT_EQ(three.n_active, 3);
  EXPECT_EQ(three.locked.size(), 6u);  // the wrist and the fingers
}

}  // namespace
}  // namespace fbv::test
