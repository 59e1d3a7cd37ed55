// MuJoCo as an independent oracle of the shipped models' dynamics: the MJCF export loaded in
// MuJoCo gives the same mass matrix (mj_fullM) and bias forces (qfrc_bias = C(x,xd)xd + raw g)
// as fbverify at random states of the domain. The comparison is split in two so that each
// tolerance means one thing: MuJoCo against fbverify on the exported model (both engines, same
// numbers), and the exported model against robot.rigid (the tiny masses MuJoCo needs).
#include <gtest/gtest.h>

#include <cctype>

#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/simulate/mjcf_export.hpp"
#include "fbv/simulate/mujoco_model.hpp"
#include "test_models.hpp"

namespace fbv::test {
namespace {

constexpr int kStates = 100;
constexpr double kEngineTolerance = 1e-9;    // MuJoCo vs fbverify, relative
// Effect of kMjcfMinimumMass/-Inertia, relative: the rover's two 1e-9 kg virtual bodies add
// 2e-9 to H_zz = 26.4 kg, i.e. 7.6e-11.
constexpr double kTinyMassTolerance = 1e-10;

// H and C(x,xd)xd + raw g of a double model.
std::pair<Eigen::MatrixXd, Eigen::VectorXd> fbv_dynamics(const ModelTpl<double>& model, const Eigen::VectorXd& x,
                                                         const Eigen::VectorXd& xd) {
  DataTpl<double> data(model);
  const Eigen::MatrixXd H = mass_matrix(model, data, x);
  const Eigen::VectorXd bias = coriolis_times_velocity(model, data, x, xd) + gravity_vector(model, data, x);
  return {H, bias};
}

class MujocoOracle : public ::testing::TestWithParam<const char*> {};

TEST_P(MujocoOracle, ExportHasRk4AndNoGeomsDampingOrArmature) {
  const RobotModel robot = load_robot_model(shipped_model(GetParam()));
  const MujocoModel mujoco(robot);
  const mjModel& m = mujoco.model();
  EXPECT_EQ(m.nv, robot.nq());
  EXPECT_EQ(m.nq, robot.nq());
  EXPECT_EQ(m.ngeom, 0);
  EXPECT_EQ(m.opt.integrator, mjINT_RK4);
  EXPECT_EQ(m.opt.timestep, 0.001);
  for (int d = 0; d < m.nv; ++d) {
    EXPECT_EQ(m.dof_damping[d], 0.0);
    EXPECT_EQ(m.dof_armature[d], 0.0);
  }
  const ModelTpl<double> rigid = robot.rigid.cast<double>();
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.opt.gravity[k], rigid.gravity[k]);
}

TEST_P(MujocoOracle, MassMatrixAndBiasForcesMatchFbverify) {
  const RobotModel robot = load_robot_model(shipped_model(GetParam()));
  const MujocoModel mujoco(robot);
  MujocoModel::Data data(mujoco);
  const ModelTpl<double> exported = mjcf_rigid_model(robot), original = robot.rigid.cast<double>();
  StateSampler sampler(robot, 42);
  double worst_H = 0, worst_bias = 0, tiny_H = 0, tiny_bias = 0, total_H = 0, total_bias = 0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd x = sampler.state(), xd = sampler.velocity(2.0);
    const auto [mj_H, mj_bias] = mujoco.mass_matrix_and_bias(data, x, xd);
    const auto [ex_H, ex_bias] = fbv_dynamics(exported, x, xd);
    const auto [H, bias] = fbv_dynamics(original, x, xd);
    worst_H = std::max(worst_H, relative_error(mj_H, ex_H));
    worst_bias = std::max(worst_bias, relative_error(mj_bias, ex_bias));
    tiny_H = std::max(tiny_H, relative_error(ex_H, H));
    tiny_bias = std::max(tiny_bias, relative_error(ex_bias, bias));
    total_H = std::max(total_H, relative_error(mj_H, H));
    total_bias = std::max(total_bias, relative_error(mj_bias, bias));
  }
  const std::string name = std::string(GetParam());
  report_worst(name + " H: MuJoCo vs fbverify (exported model)", worst_H);
  report_worst(name + " C xd + g: MuJoCo vs fbverify (exported model)", worst_bias);
  report_worst(name + " H: tiny-mass effect", tiny_H);
  report_worst(name + " C xd + g: tiny-mass effect", tiny_bias);
  report_worst(name + " H: MuJoCo vs fbverify (robot.rigid)", total_H);
  report_worst(name + " C xd + g: MuJoCo vs fbverify (robot.rigid)", total_bias);
  EXPECT_LE(worst_H, kEngineTolerance);
  EXPECT_LE(worst_bias, kEngineTolerance);
  EXPECT_LE(tiny_H, kTinyMassTolerance);
  EXPECT_LE(tiny_bias, kTinyMassTolerance);
  EXPECT_LE(total_H, kEngineTolerance + kTinyMassTolerance);
  EXPECT_LE(total_bias, kEngineTolerance + kTinyMassTolerance);
}

INSTANTIATE_TEST_SUITE_P(ShippedModels, MujocoOracle,
                         ::testing::Values("planar/model.yaml", "rover/model.yaml", "rover/model-wrist.yaml",
                                           "jaco-on-rover/model.yaml", "jaco-on-rover/model-3-joints.yaml"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace fbv::test
