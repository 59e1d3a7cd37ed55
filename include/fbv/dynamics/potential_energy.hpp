// Gravitational potential energy P_g(q), whose gradient is g(q).
#pragma once

#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/kinematics.hpp"
#include "fbv/dynamics/spatial.hpp"

namespace fbv {

// P_g = −Σ_i gravity · (R_i h_i + p_i m_i) = −Σ_i m_i gravity · p_com,i, with the body frames
// (R_i, p_i) placed in the world frame by forward kinematics (fills data.oMi): a path independent of gravity_vector's, which tests
// compare against.
template <class M, class S>
S potential_energy(const ModelTpl<M>& model, DataTpl<S>& data, const VectorX<S>& q) {
  forward_kinematics(model, data, q);
  const Vector3<S> gravity = lift<S>(model.gravity);
  S energy(0.0);
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const Placement<S>& placement = data.oMi[i];
    const Vector3<S> weighted_com = placement.rotation * lift<S>(model.bodies[i].first_moment) +
                                    placement.translation * lift<S>(model.bodies[i].mass);
    energy -= gravity.dot(weighted_com);
  }
  return energy;
}

}  // namespace fbv
