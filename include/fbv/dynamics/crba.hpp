// Mass matrix by the composite rigid body algorithm (Featherstone, RBDA §6.2), in body frames.
#pragma once

#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/kinematics.hpp"
#include "fbv/dynamics/spatial.hpp"

namespace fbv {

// Fills and returns data.H, the full symmetric mass matrix H(q). The composite inertias and the
// forces F = Ycrb_i S_i only ever move towards the root, so every rotation is applied once per
// quantity (no round trip through a joint, which would double interval widths); both triangles
// hold the same value, so H is exactly symmetric in every scalar.
template <class M, class S>
const MatrixX<S>& mass_matrix(const ModelTpl<M>& model, DataTpl<S>& data, const VectorX<S>& q) {
  compute_joint_placements(model, data, q);
  const int n = static_cast<int>(model.joints.size());
  for (int i = 0; i < n; ++i) data.Ycrb[i] = spatial_inertia<S>(model.bodies[i]);
  data.H.setZero();
  for (int i = n - 1; i >= 0; --i) {
    const auto& joint = model.joints[i];
    Force<S> force = data.Ycrb[i] * joint_motion_subspace<S>(joint);
    data.H(joint.coordinate, joint.coordinate) = generalized_force(joint, force);
    for (int j = i; model.joints[j].parent >= 0; j = model.joints[j].parent) {
      force = act(data.liMi[j], force);
      const auto& ancestor = model.joints[model.joints[j].parent];
      data.H(joint.coordinate, ancestor.coordinate) =
          data.H(ancestor.coordinate, joint.coordinate) = generalized_force(ancestor, force);
    }
    if (joint.parent >= 0) data.Ycrb[joint.parent] += act(data.liMi[i], data.Ycrb[i]);
  }
  return data.H;
}

}  // namespace fbv
