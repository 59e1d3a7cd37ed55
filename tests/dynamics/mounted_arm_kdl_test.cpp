// A URDF mounted on a declared base (`base:` and `mount:` in the model file) against the
// wrapper URDF a user wrote before (a vehicle link with the base's inertial, a fixed joint at
// the mount to the arm's root link), the latter's rigid model run through Orocos KDL: H, g and
// C(x,xd)xd agree at random states of the domain, so the loader places the base's inertia in the
// pivot's frame and the arm at the mount as a fixed joint in a URDF would.
#include <gtest/gtest.h>

#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "boxes.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "kdl_model.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

constexpr int kStates = 200;
constexpr double kTolerance = 1e-9;

// The base and the mount, as the model file declares them and as the wrapper URDF spells them.
// A rotated mount and an off-axis COM with products of inertia: a frame or sign mistake shows.
constexpr std::string_view kBaseAndMount = R"yaml(
base:
  mass: 60.5
  com: [0.03, -0.02, 0.1]
  inertia: {ixx: 2.1, iyy: 3.4, izz: 4.0, ixy: 0.1, ixz: -0.05, iyz: 0.02}
mount: {xyz: [0.25, -0.04, 0.2], rpy: [0.1, -0.3, 1.2]}
)yaml";
constexpr std::string_view kWrapperRoot = R"urdf(<robot name="tiny">
  <link name="vehicle">
    <inertial>
      <origin xyz="0.03 -0.02 0.1" rpy="0 0 0"/>
      <mass value="60.5"/>
      <inertia ixx="2.1" ixy="0.1" ixz="-0.05" iyy="3.4" iyz="0.02" izz="4.0"/>
    </inertial>
  </link>
  <joint name="mount" type="fixed">
    <parent link="vehicle"/>
    <child link="base"/>
    <origin xyz="0.25 -0.04 0.2" rpy="0.1 -0.3 1.2"/>
  </joint>)urdf";

Eigen::VectorXd kdl_rnea(const ModelTpl<double>& model, const KDL::Tree& tree, const Eigen::Vector3d& gravity,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  KDL::TreeIdSolver_RNE solver(tree, to_kdl(gravity));
  KDL::JntArray torques(model.nq());
  EXPECT_EQ(solver.CartToJnt(to_kdl_joints(model, q), to_kdl_joints(model, qd), to_kdl_joints(model, qdd),
                             KDL::WrenchMap(), torques),
            0);
  return from_kdl_joints(model, torques);
}

TEST(MountedArmVsKdl, BaseAndMountMatchTheWrapperUrdf) {
  const ScratchDir mounted_dir, wrapper_dir;
  const RobotModel mounted =
      load_robot_model(write_tiny_model(mounted_dir, std::string(kTinyModel) + std::string(kBaseAndMount)));
  const RobotModel wrapper = load_robot_model(
      write_tiny_model(wrapper_dir, kTinyModel, replaced(std::string(kTinyUrdf), "<robot name=\"tiny\">", kWrapperRoot)));
  ASSERT_EQ(mounted.nq(), wrapper.nq());
  EXPECT_TRUE(mounted.total_mass.contains(wrapper.total_mass.midpoint()));
  EXPECT_TRUE(mounted.cancelled_weight.at(0).contains(wrapper.cancelled_weight.at(0).midpoint()));

  const ModelTpl<double> model = mounted.rigid.cast<double>(), reference = wrapper.rigid.cast<double>();
  const KDL::Tree tree = to_kdl_tree(reference);
  DataTpl<double> data(model);
  StateSampler sampler(mounted, 15);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
  double worst_H = 0, worst_g = 0, worst_cqd = 0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = sampler.state(), qd = sampler.velocity(2.0);
    Eigen::MatrixXd H(model.nq(), model.nq());
    for (int j = 0; j < model.nq(); ++j)
      H.col(j) = kdl_rnea(reference, tree, Eigen::Vector3d::Zero(), q, zero, Eigen::VectorXd::Unit(model.nq(), j));
    worst_H = std::max(worst_H, relative_error(mass_matrix(model, data, q), H));
    worst_g = std::max(worst_g, relative_error(gravity_vector(model, data, q),
                                               kdl_rnea(reference, tree, reference.gravity, q, zero, zero)));
    worst_cqd = std::max(worst_cqd, relative_error(coriolis_times_velocity(model, data, q, qd),
                                                   kdl_rnea(reference, tree, Eigen::Vector3d::Zero(), q, qd, zero)));
  }
  report_worst("mounted tiny arm H vs KDL (wrapper URDF)", worst_H);
  report_worst("mounted tiny arm g vs KDL (wrapper URDF)", worst_g);
  report_worst("mounted tiny arm C(x,xd)xd vs KDL (wrapper URDF)", worst_cqd);
  EXPECT_LT(worst_H, kTolerance);
  EXPECT_LT(worst_g, kTolerance);
  EXPECT_LT(worst_cqd, kTolerance);
}

// The base moves with the passive joints and with nothing else: H's passive block gains the
// base's inertia and the active block does not change.
TEST(MountedArmVsKdl, BaseAddsToThePassiveBlockOnly) {
  const ScratchDir plain_dir, mounted_dir;
  const std::string base_only = "base: {mass: 60.5, com: [0.03, -0.02, 0.1], inertia: {ixx: 2.1, iyy: 3.4, izz: 4.0}}\n";
  const RobotModel plain = load_robot_model(write_tiny_model(plain_dir));
  const RobotModel mounted = load_robot_model(write_tiny_model(mounted_dir, std::string(kTinyModel) + base_only));
  const ModelTpl<double> a = plain.rigid.cast<double>(), b = mounted.rigid.cast<double>();
  DataTpl<double> da(a), db(b);
  StateSampler sampler(plain, 16);
  const int np = plain.n_passive;
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = sampler.state();
    const Eigen::MatrixXd Ha = mass_matrix(a, da, q), Hb = mass_matrix(b, db, q);
    EXPECT_LT(relative_error(Ha.bottomRightCorner(plain.n_active, plain.n_active),
                             Hb.bottomRightCorner(plain.n_active, plain.n_active)),
              1e-14);
    EXPECT_LT(relative_error(Ha.topRightCorner(np, plain.n_active), Hb.topRightCorner(np, plain.n_active)), 1e-14);
    EXPECT_GT(Hb(0, 0) - Ha(0, 0), 60.4);  // z carries the base's mass
  }
}

}  // namespace
}  // namespace fbv::test
