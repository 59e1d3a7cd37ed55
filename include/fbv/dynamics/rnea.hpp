// Inverse dynamics by the recursive Newton–Euler algorithm (Featherstone, RBDA §5.3), in body
// frames.
#pragma once

#include <type_traits>

#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/kinematics.hpp"
#include "fbv/dynamics/spatial.hpp"

namespace fbv {

namespace detail {

// Both passes, writing the generalized forces into tau. qdd == nullptr means zero joint
// accelerations and with_gravity == false a gravity-free world: the terms are left out rather
// than computed and subtracted afterwards, so they add nothing to interval widths.
template <class M, class S>
void rnea_passes(const ModelTpl<M>& model, DataTpl<S>& data, const VectorX<S>& q,
                 const VectorX<S>& qd, const std::type_identity_t<VectorX<S>>* qdd,
                 bool with_gravity, VectorX<S>& tau) {
  compute_joint_placements(model, data, q);
  // Gravity enters as an upward acceleration of the world (RBDA §5.3).
  Motion<S> world_acceleration;
  if (with_gravity) world_acceleration.linear = -lift<S>(model.gravity);
  const int n = static_cast<int>(model.joints.size());
  for (int i = 0; i < n; ++i) {
    const auto& joint = model.joints[i];
    const Placement<S>& placement = data.liMi[i];
    const Motion<S> subspace = joint_motion_subspace<S>(joint);
    const Motion<S> joint_velocity = subspace * qd[joint.coordinate];
    if (joint.parent < 0) {
      data.v[i] = joint_velocity;
      data.a[i] = act_inv(placement, world_acceleration);
    } else {
      const Motion<S> carried_velocity = act_inv(placement, data.v[joint.parent]);
      data.v[i] = carried_velocity + joint_velocity;
      // v_i × vJ = v_parent × vJ exactly (vJ × vJ = 0); the latter is what intervals see too.
      data.a[i] =
          act_inv(placement, data.a[joint.parent]) + cross(carried_velocity, joint_velocity);
    }
    if (qdd) data.a[i] += subspace * (*qdd)[joint.coordinate];
    const SpatialInertia<S> inertia = spatial_inertia<S>(model.bodies[i]);
    data.f[i] = inertia * data.a[i] + cross(data.v[i], inertia * data.v[i]);
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto& joint = model.joints[i];
    tau[joint.coordinate] = generalized_force(joint, data.f[i]);
    if (joint.parent >= 0) data.f[joint.parent] += act(data.liMi[i], data.f[i]);
  }
}

}  // namespace detail

// Fills and returns data.tau = H(q) qdd + C(q, qd) qd + g(q), with gravity model.gravity.
template <class M, class S>
const VectorX<S>& rnea(const ModelTpl<M>& model, DataTpl<S>& data, const VectorX<S>& q,
                       const VectorX<S>& qd, const VectorX<S>& qdd) {
  detail::rnea_passes(model, data, q, qd, &qdd, true, data.tau);
  return data.tau;
}

}  // namespace fbv
