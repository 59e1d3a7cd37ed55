// Generalized gravity g(q) = ∂P_g/∂q (raw: any spring preload is the caller's business).
#pragma once

#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/kinematics.hpp"
#include "fbv/dynamics/spatial.hpp"

namespace fbv {

// Fills and returns data.g, equal to rnea(q, 0, 0), from subtree masses M_i and first moments
// h_i: joint i holds its subtree against gravity with the wrench (g_i × h_i, −M_i g_i) about
// origin i, g_i being gravity in frame i. g_i is rotated down the tree and h_i up, once each;
// the RNEA instead rotates gravity into every body and each body's force back to the root, so
// on intervals it pays for every rotation twice. Each entry is then a product of a factor that
// depends on joint i and those above it only, and one that depends on those below it only.
template <class M, class S>
const VectorX<S>& gravity_vector(const ModelTpl<M>& model, DataTpl<S>& data, const VectorX<S>& q) {
  compute_joint_placements(model, data, q);
  const int n = static_cast<int>(model.joints.size());
  const Vector3<S> gravity = lift<S>(model.gravity);
  for (int i = 0; i < n; ++i) {
    const int parent = model.joints[i].parent;
    data.gravity_in_body[i] =
        data.liMi[i].rotation.transpose() * (parent < 0 ? gravity : data.gravity_in_body[parent]);
    const auto& body = model.bodies[i];
    data.subtree_mass[i] = lift<S>(body.mass);
    data.subtree_first_moment[i] = lift<S>(body.first_moment);
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto& joint = model.joints[i];
    const Vector3<S>& g_i = data.gravity_in_body[i];
    const Force<S> holding{g_i.cross(data.subtree_first_moment[i]), -(g_i * data.subtree_mass[i])};
    data.g[joint.coordinate] = generalized_force(joint, holding);
    if (joint.parent >= 0) {
      const Placement<S>& placement = data.liMi[i];
      data.subtree_mass[joint.parent] += data.subtree_mass[i];
      data.subtree_first_moment[joint.parent] += placement.rotation * data.subtree_first_moment[i] +
                                                 placement.translation * data.subtree_mass[i];
    }
  }
  return data.g;
}

}  // namespace fbv
