// A robot model loaded in MuJoCo from fbverify's MJCF export (fbv/simulate/mjcf_export.hpp): the
// independent engine that the closed-loop simulation steps and that tests use as an oracle of
// H and C(x,xd)xd + g. Coordinates are fbverify's (x in model order); the map to MuJoCo's dofs
// is by joint name. The mjModel is read-only after loading, so one MujocoModel serves several
// threads, each with its own MujocoModel::Data.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "fbv/model/robot_model.hpp"

namespace fbv {

class MujocoModel {
 public:
  // Loads export_mjcf(robot).
  explicit MujocoModel(const RobotModel& robot);
  // Loads an MJCF document whose joints are named as robot's coordinates.
  MujocoModel(const RobotModel& robot, const std::string& mjcf);

  const mjModel& model() const { return *model_; }
  int nq() const { return static_cast<int>(dofs_.size()); }

  // Scratch space for one thread's evaluations.
  class Data {
   public:
    explicit Data(const MujocoModel& owner);
    mjData* get() const { return data_.get(); }

   private:
    std::unique_ptr<mjData, void (*)(mjData*)> data_;
  };

  // Forward dynamics: xdd = H(x)^-1 (force - C(x,xd)xd - g(x)), with `force` the generalized
  // forces on every coordinate (qfrc_applied); all NaN once MuJoCo has warned on this Data
  // (MuJoCo's own printing of warnings is switched off).
  Eigen::VectorXd acceleration(Data& data, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                               const Eigen::VectorXd& force) const;
  // H(x) (mj_fullM) and the bias forces C(x,xd)xd + raw g(x) (qfrc_bias).
  std::pair<Eigen::MatrixXd, Eigen::VectorXd> mass_matrix_and_bias(Data& data, const Eigen::VectorXd& x,
                                                                   const Eigen::VectorXd& xd) const;
  // Kinetic plus gravitational potential energy as MuJoCo computes them (mjENBL_ENERGY), the
  // potential up to MuJoCo's own constant.
  double mechanical_energy(Data& data, const Eigen::VectorXd& x, const Eigen::VectorXd& xd) const;

 private:
  void set_state(mjData* d, const Eigen::VectorXd& x, const Eigen::VectorXd& xd) const;

  std::unique_ptr<mjModel, void (*)(mjModel*)> model_;
  std::vector<int> dofs_;  // MuJoCo's dof (= qpos address: hinge and slide joints only) per coordinate
};

}  // namespace fbv
