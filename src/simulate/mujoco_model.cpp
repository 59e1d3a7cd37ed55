#include "fbv/simulate/mujoco_model.hpp"

#include <cstring>
#include <limits>
#include <stdexcept>

#include "fbv/simulate/mjcf_export.hpp"

namespace fbv {
namespace {

// An MJCF document loaded through MuJoCo's virtual file system (no file on disk).
mjModel* load_mjcf(const std::string& xml) {
  const auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo VFS full");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "model.xml")], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML("model.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("MuJoCo rejected the MJCF: ") + error + "\n" + xml);
  return model;
}

// MuJoCo prints its warnings on stdout (where `simulate --json` writes). They are read from
// mjData's counters instead (acceleration()), so the printing is switched off, once.
void silence_mujoco_warnings() {
  static const bool done = [] {
    mju_user_warning = [](const char*) {};
    return true;
  }();
  (void)done;
}

bool any_warning(const mjData* d) {
  for (int k = 0; k < mjNWARNING; ++k)
    if (d->warning[k].number > 0) return true;
  return false;
}

}  // namespace

MujocoModel::MujocoModel(const RobotModel& robot) : MujocoModel(robot, export_mjcf(robot)) {}

MujocoModel::MujocoModel(const RobotModel& robot, const std::string& mjcf) : model_(load_mjcf(mjcf), mj_deleteModel) {
  if (model_->nq != robot.nq() || model_->nv != robot.nq())
    throw std::runtime_error("the MJCF has " + std::to_string(model_->nv) + " dofs, the model " +
                             std::to_string(robot.nq()) + " coordinates");
  for (const auto& c : robot.coordinates) {
    const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, c.name.c_str());
    if (joint < 0) throw std::runtime_error("no MuJoCo joint " + c.name);
    dofs_.push_back(model_->jnt_dofadr[joint]);
  }
  model_->opt.enableflags |= mjENBL_ENERGY;
  silence_mujoco_warnings();
}

MujocoModel::Data::Data(const MujocoModel& owner) : data_(mj_makeData(owner.model_.get()), mj_deleteData) {}

void MujocoModel::set_state(mjData* d, const Eigen::VectorXd& x, const Eigen::VectorXd& xd) const {
  for (int i = 0; i < nq(); ++i) {
    d->qpos[dofs_[i]] = x[i];
    d->qvel[dofs_[i]] = xd[i];
  }
}

Eigen::VectorXd MujocoModel::acceleration(Data& data, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                          const Eigen::VectorXd& force) const {
  mjData* d = data.get();
  set_state(d, x, xd);
  for (int i = 0; i < nq(); ++i) d->qfrc_applied[dofs_[i]] = force[i];
  mj_forward(model_.get(), d);
  // A warning (a mass matrix factorised only by clamping its pivots, a huge value) means the
  // state has left anything physical: NaN, which the integrator reports as divergence.
  if (any_warning(d)) return Eigen::VectorXd::Constant(nq(), std::numeric_limits<double>::quiet_NaN());
  Eigen::VectorXd xdd(nq());
  for (int i = 0; i < nq(); ++i) xdd[i] = d->qacc[dofs_[i]];
  return xdd;
}

std::pair<Eigen::MatrixXd, Eigen::VectorXd> MujocoModel::mass_matrix_and_bias(Data& data, const Eigen::VectorXd& x,
                                                                              const Eigen::VectorXd& xd) const {
  mjData* d = data.get();
  const int n = nq();
  set_state(d, x, xd);
  mj_forward(model_.get(), d);
  std::vector<mjtNum> full(n * n);
  mj_fullM(model_.get(), full.data(), d->qM);
  Eigen::MatrixXd H(n, n);
  Eigen::VectorXd bias(n);
  for (int i = 0; i < n; ++i) {
    bias[i] = d->qfrc_bias[dofs_[i]];
    for (int j = 0; j < n; ++j) H(i, j) = full[dofs_[i] * n + dofs_[j]];
  }
  return {H, bias};
}

double MujocoModel::mechanical_energy(Data& data, const Eigen::VectorXd& x, const Eigen::VectorXd& xd) const {
  mjData* d = data.get();
  set_state(d, x, xd);
  mj_forward(model_.get(), d);
  return d->energy[0] + d->energy[1];
}

}  // namespace fbv
