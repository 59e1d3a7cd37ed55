// Minimal spatial algebra (Featherstone's 6-vectors as pairs of 3-vectors), templated on the
// scalar, for the dynamics algorithms. Frames follow the model: a Placement maps child
// coordinates to parent coordinates, p_parent = rotation * p_child + translation.
//
// Every algorithm computes in one scalar S, the scalar of its Data and of q; the model's scalar M
// is S itself or the value type of a Dual S (nested or not), whose constants are lifted into S.
// Lifting model constants at the point of use, rather than casting the whole model, lets a
// single Model serve double, Interval and Dual evaluations alike. Interval evaluations run in
// the caller's fbv::RoundingScope (one per task, not one per call).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fbv/core/dual.hpp"
#include "fbv/core/scalar.hpp"
#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

// A model constant as a constant of scalar S.
template <class S, class M>
S lift(const M& x) {
  return S(x);
}
template <class S, class M, int R, int C>
Eigen::Matrix<S, R, C> lift(const Eigen::Matrix<M, R, C>& x) {
  return x.template cast<S>();
}

// A spatial motion (velocity or acceleration) at the frame origin, in frame coordinates.
template <class S>
struct Motion {
  Vector3<S> angular = Vector3<S>::Zero();
  Vector3<S> linear = Vector3<S>::Zero();
};

// A spatial force: the moment about the frame origin and the resultant, in frame coordinates.
template <class S>
struct Force {
  Vector3<S> angular = Vector3<S>::Zero();
  Vector3<S> linear = Vector3<S>::Zero();
};

template <class S>
Motion<S> operator+(const Motion<S>& x, const Motion<S>& y) {
  return {x.angular + y.angular, x.linear + y.linear};
}
template <class S>
Motion<S>& operator+=(Motion<S>& x, const Motion<S>& y) {
  x.angular += y.angular;
  x.linear += y.linear;
  return x;
}
template <class S>
Motion<S> operator*(const Motion<S>& x, const S& s) {
  return {x.angular * s, x.linear * s};
}

template <class S>
Force<S> operator+(const Force<S>& x, const Force<S>& y) {
  return {x.angular + y.angular, x.linear + y.linear};
}
template <class S>
Force<S>& operator+=(Force<S>& x, const Force<S>& y) {
  x.angular += y.angular;
  x.linear += y.linear;
  return x;
}

// parent_M_child = parent_M_mid * mid_M_child.
template <class S>
Placement<S> operator*(const Placement<S>& parent_mid, const Placement<S>& mid_child) {
  return {parent_mid.rotation * mid_child.rotation,
          parent_mid.rotation * mid_child.translation + parent_mid.translation};
}

// A motion given in the child frame of m, expressed in its parent frame.
template <class S>
Motion<S> act(const Placement<S>& m, const Motion<S>& v) {
  Motion<S> r;
  r.angular = m.rotation * v.angular;
  r.linear = m.rotation * v.linear + m.translation.cross(r.angular);
  return r;
}

// A motion given in the parent frame of m, expressed in its child frame.
template <class S>
Motion<S> act_inv(const Placement<S>& m, const Motion<S>& v) {
  return {m.rotation.transpose() * v.angular,
          m.rotation.transpose() * (v.linear - m.translation.cross(v.angular))};
}

// A force given in the child frame of m, expressed in its parent frame.
template <class S>
Force<S> act(const Placement<S>& m, const Force<S>& f) {
  Force<S> r;
  r.linear = m.rotation * f.linear;
  r.angular = m.rotation * f.angular + m.translation.cross(r.linear);
  return r;
}

// v ×m w: the rate of change of motion w carried by velocity v.
template <class S>
Motion<S> cross(const Motion<S>& v, const Motion<S>& w) {
  return {v.angular.cross(w.angular), v.angular.cross(w.linear) + v.linear.cross(w.angular)};
}

// v ×* f: the rate of change of force f carried by velocity v.
template <class S>
Force<S> cross(const Motion<S>& v, const Force<S>& f) {
  return {v.angular.cross(f.angular) + v.linear.cross(f.linear), v.angular.cross(f.linear)};
}

// Rigid-body inertia about the frame origin (mass, first moment, rotational inertia about the
// origin): the model's Inertia, see fbv/model/rigid_body_model.hpp for its algebra (+=, act).
template <class S>
using SpatialInertia = Inertia<S>;

// The spatial inertia of a model body in its own frame, as a constant of scalar S.
template <class S, class M>
SpatialInertia<S> spatial_inertia(const Inertia<M>& body) {
  return {lift<S>(body.mass), lift<S>(body.first_moment), lift<S>(body.rotational)};
}

// Momentum I v of a body moving with velocity v.
template <class S>
Force<S> operator*(const SpatialInertia<S>& inertia, const Motion<S>& v) {
  return {inertia.rotational * v.angular + inertia.first_moment.cross(v.linear),
          v.linear * inertia.mass - inertia.first_moment.cross(v.angular)};
}

// ---- joints ---------------------------------------------------------------------------------

// Body frame of a joint (the joint frame moved by q) in the parent body's frame. A revolute
// joint costs one sincos: with u = R0 a its axis in the parent frame, R0 Rot(a, q) is
// u aᵀ + cos q (R0 − u aᵀ) + sin q R0 [a]× (Rodrigues): sin q and cos q appear once in every
// entry, where the product R0 Rot(a, q) repeats them and so widens interval entries. The
// constant factors are computed in the model's scalar M (S is M or a Dual over it).
template <class S, class Joint>
Placement<S> joint_placement(const Joint& joint, const S& q) {
  using M = typename decltype(joint.axis)::Scalar;
  const Matrix3<M>& r0 = joint.placement.rotation;
  const Vector3<M>& a = joint.axis;
  const Vector3<M> u = r0 * a;
  Placement<S> m;
  m.translation = lift<S>(joint.placement.translation);
  if (joint.type == JointType::kPrismatic) {
    m.rotation = lift<S>(r0);
    for (int i = 0; i < 3; ++i) m.translation[i] += q * u[i];
    return m;
  }
  const auto [sin_q, cos_q] = sincos(q);
  for (int j = 0; j < 3; ++j) {
    const int k = (j + 1) % 3, l = (j + 2) % 3;
    const Vector3<M> axis_cross = r0.col(k) * a[l] - r0.col(l) * a[k];  // column j of R0 [a]×
    for (int i = 0; i < 3; ++i) {
      const M along_axis = u[i] * a[j];
      m.rotation(i, j) = cos_q * (r0(i, j) - along_axis) + sin_q * axis_cross[i] + along_axis;
    }
  }
  return m;
}

// The joint's motion subspace S (a unit rate of q) in the body frame, where the axis is fixed.
template <class S, class Joint>
Motion<S> joint_motion_subspace(const Joint& joint) {
  Motion<S> s;
  (joint.type == JointType::kPrismatic ? s.linear : s.angular) = lift<S>(joint.axis);
  return s;
}

// Sᵀ f: the generalized force along the joint of a force f given in its body frame.
template <class S, class Joint>
S generalized_force(const Joint& joint, const Force<S>& f) {
  const Vector3<S>& along = joint.type == JointType::kPrismatic ? f.linear : f.angular;
  return along[0] * joint.axis[0] + along[1] * joint.axis[1] + along[2] * joint.axis[2];
}

}  // namespace fbv
