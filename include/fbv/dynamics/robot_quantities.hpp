// The quantities of the paper evaluated for a RobotModel, generic over the scalar: the model's
// constants are lifted to S (Interval enclosures; for S = double, pass the midpoint model).
//   mass_matrix_of        H(x)
//   effective_gravity     g_eff(x) = dP_g/dx minus the weight terms the spring preload cancels (0)
//   suspension_stiffness  K_s(x_p), suspension_damping B_s(x_p) (as written, not symmetrised)
#pragma once

#include <span>

#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv {

template <class S, class M>
MatrixX<S> mass_matrix_of(const ModelTpl<M>& rigid, const VectorX<S>& x) {
  DataTpl<S> data(rigid);
  return mass_matrix(rigid, data, x);
}

template <class S, class M>
VectorX<S> effective_gravity(const RobotModel& robot, const ModelTpl<M>& rigid,
                             const VectorX<S>& x) {
  DataTpl<S> data(rigid);
  VectorX<S> g = gravity_vector(rigid, data, x);
  // The loader admits only coordinates whose raw entry is the constant total weight along their
  // axis, which the preload cancels: the effective entry is exactly 0. Subtracting the two
  // enclosures instead would leave their widths, which an uncertain payload mass makes large.
  for (const int k : robot.weight_cancelled) g[k] = S(0.0);
  return g;
}

template <class S>
MatrixX<S> suspension_stiffness(const RobotModel& robot, const VectorX<S>& x_p) {
  return robot.suspension.stiffness_at<S>(std::span<const S>(x_p.data(), x_p.size()));
}

template <class S>
MatrixX<S> suspension_damping(const RobotModel& robot, const VectorX<S>& x_p) {
  return robot.suspension.damping_at<S>(std::span<const S>(x_p.data(), x_p.size()));
}

}  // namespace fbv
