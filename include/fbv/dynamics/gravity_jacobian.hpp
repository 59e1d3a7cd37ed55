// ∂g/∂q, the Hessian of the potential energy, in closed form.
//
// With joint j's motion subspace s_j = (ω_j, v_j) in its body frame, gravity g_j in that frame,
// and the subtree of j's mass M_j and first moment h_j about origin j (all from
// gravity_vector), moving q_j moves the subtree's first moment by d_j = ω_j × h_j + M_j v_j.
// Joint a's torque g_a = ω_a·(g × h_a) − M_a v_a·g sees that motion through its first moment
// only when j lies in a's subtree, hence for every ancestor-or-self a of j
//     ∂g_a/∂q_j = ∂g_j/∂q_a = ω_a·(g_j × d_j)       (ω_a expressed in frame j),
// and 0 for joints on different branches. (For a = j the frame's own rotation turns g instead;
// the triple-product identities give the same expression.) Compared with differentiating
// gravity_vector by dual numbers, this costs one pass and a few cross products per pair, and
// each entry is one expression, so the matrix is symmetric by construction, also on intervals.
#pragma once

#include <vector>

#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/gravity.hpp"

namespace fbv {

template <class M, class S>
MatrixX<S> gravity_jacobian(const ModelTpl<M>& model, const VectorX<S>& q) {
  DataTpl<S> data(model);
  gravity_vector(model, data, q);  // placements, gravity per frame, subtree masses and moments
  const int n = model.nq();
  MatrixX<S> jacobian = MatrixX<S>::Zero(n, n);
  // axes[a] is ω_a in the frame of the joint being visited (valid for its ancestors-or-self).
  std::vector<std::vector<Vector3<S>>> axes(n);
  for (int j = 0; j < n; ++j) {
    const auto& joint = model.joints[j];
    const Motion<S> s = joint_motion_subspace<S>(joint);
    axes[j].assign(j + 1, Vector3<S>::Zero());
    if (joint.parent >= 0) {
      const Matrix3<S> to_child = data.liMi[j].rotation.transpose();
      for (int a = joint.parent; a >= 0; a = model.joints[a].parent) axes[j][a] = to_child * axes[joint.parent][a];
    }
    axes[j][j] = s.angular;
    const Vector3<S> moved = s.angular.cross(data.subtree_first_moment[j]) + s.linear * data.subtree_mass[j];
    const Vector3<S> torque_axis = data.gravity_in_body[j].cross(moved);
    for (int a = j; a >= 0; a = model.joints[a].parent) {
      const S entry = axes[j][a].dot(torque_axis);
      const int r = model.joints[a].coordinate, c = joint.coordinate;
      jacobian(r, c) = entry;
      jacobian(c, r) = entry;
    }
  }
  return jacobian;
}

}  // namespace fbv
