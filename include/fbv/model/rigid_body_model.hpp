// The rigid-body part of a robot model (Pinocchio-style Model; algorithms' scratch space lives
// in fbv::DataTpl, see fbv/dynamics/data.hpp). Templated on the scalar: the loader builds a
// ModelTpl<Interval> whose constants enclose the decimals of the input files; algorithms run on
// model.cast<S>() for S = double (midpoints), Interval, or Dual<...> (constants).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fbv/core/cast.hpp"
#include "fbv/core/eigen.hpp"
#include "fbv/core/interval.hpp"

namespace fbv {

template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

enum class JointType { kRevolute, kPrismatic };

// A rigid transform from a child frame to its parent: p_parent = rotation * p_child + translation.
template <class S>
struct Placement {
  Matrix3<S> rotation = Matrix3<S>::Identity();
  Vector3<S> translation = Vector3<S>::Zero();
};

// Inertia of one body about its own frame's origin, in its frame's axes: mass m, first moment
// h = m c (c the centre of mass) and rotational inertia about the origin (Featherstone's
// spatial inertia). Unlike (m, c, inertia about c) it adds up over bodies without a division by
// the mass, and an uncertain mass and COM (a payload interval, fbv/model/payload.hpp) enter
// through h = m c once instead of through m, c and m c separately.
template <class S>
struct Inertia {
  S mass = S(0.0);
  Vector3<S> first_moment = Vector3<S>::Zero();
  Matrix3<S> rotational = Matrix3<S>::Zero();
};

namespace detail {
// What a rotational inertia about origin O gains when taken about a new origin at which O
// sits at t: [t]x^T[h]x + [h']x^T[t]x, with h the first moment about O and h' = h + m t the one
// about the new origin. Written entry by entry, each entry using each component of h at most
// twice.
template <class S>
Matrix3<S> parallel_axis_shift(const Vector3<S>& t, const Vector3<S>& h, const Vector3<S>& shifted_h) {
  Matrix3<S> r;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    r(i, i) = t[j] * (h[j] + shifted_h[j]) + t[k] * (h[k] + shifted_h[k]);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) r(i, j) = r(j, i) = -(t[j] * shifted_h[i] + t[i] * h[j]);
  return r;
}
}  // namespace detail

// The inertia of a body of mass m with centre of mass c and rotational inertia I_c about c.
template <class S>
Inertia<S> inertia_from_com(const S& mass, const Vector3<S>& com, const Matrix3<S>& about_com) {
  const Vector3<S> first_moment = com * mass;
  return {mass, first_moment, about_com + detail::parallel_axis_shift<S>(com, Vector3<S>::Zero(), first_moment)};
}

// The centre of mass and the rotational inertia about it (for exporters; a massless body has
// its COM at the origin).
template <class S>
Vector3<S> centre_of_mass(const Inertia<S>& body) {
  return body.mass == S(0.0) ? Vector3<S>::Zero() : Vector3<S>(body.first_moment / body.mass);
}
template <class S>
Matrix3<S> rotational_about_com(const Inertia<S>& body) {
  const Vector3<S> c = centre_of_mass(body);
  return body.rotational - detail::parallel_axis_shift<S>(c, Vector3<S>::Zero(), Vector3<S>(c * body.mass));
}

template <class S>
Inertia<S>& operator+=(Inertia<S>& x, const Inertia<S>& y) {
  x.mass += y.mass;
  x.first_moment += y.first_moment;
  x.rotational += y.rotational;
  return x;
}

// An inertia given in the child frame of m, expressed in its parent frame.
template <class S>
Inertia<S> act(const Placement<S>& m, const Inertia<S>& inertia) {
  const Matrix3<S>& rotation = m.rotation;
  Inertia<S> r;
  r.mass = inertia.mass;
  const Vector3<S> rotated_h = rotation * inertia.first_moment;
  r.first_moment = rotated_h + m.translation * inertia.mass;
  const Matrix3<S> rotation_inertia = rotation * inertia.rotational;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      r.rotational(i, j) = r.rotational(j, i) = rotation_inertia.row(i).dot(rotation.row(j));
  r.rotational += detail::parallel_axis_shift<S>(m.translation, rotated_h, r.first_moment);
  return r;
}

template <class S>
struct ModelTpl {
  struct Joint {
    std::string name;
    JointType type = JointType::kRevolute;
    int parent = -1;         // index of the parent joint (its body); -1 = the fixed world
    Placement<S> placement;  // joint frame in the parent body's frame, at q = 0
    Vector3<S> axis;         // unit axis in the joint frame; the body frame is the moved joint frame
    int coordinate = 0;      // index of this joint's coordinate in q
  };

  std::vector<Joint> joints;        // topological order: joints[i].parent < i
  std::vector<Inertia<S>> bodies;   // bodies[i] moves with joints[i] (fixed children merged in)
  Vector3<S> gravity = Vector3<S>::Zero();  // in the world frame, e.g. (0, 0, -9.81)

  int nq() const { return static_cast<int>(joints.size()); }

  template <class To>
  ModelTpl<To> cast() const;
};

using Model = ModelTpl<Interval>;

namespace detail {
template <class To, class From, int R, int C>
Eigen::Matrix<To, R, C> cast_matrix(const Eigen::Matrix<From, R, C>& m) {
  Eigen::Matrix<To, R, C> r(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = scalar_cast<To>(m(i, j));
  return r;
}
}  // namespace detail

// Only ModelTpl<Interval> is ever cast (it is what the loader produces).
template <class S>
template <class To>
ModelTpl<To> ModelTpl<S>::cast() const {
  static_assert(std::is_same_v<S, Interval>, "cast from the Interval model");
  ModelTpl<To> r;
  r.joints.reserve(joints.size());
  for (const auto& j : joints) {
    typename ModelTpl<To>::Joint k;
    k.name = j.name;
    k.type = j.type;
    k.parent = j.parent;
    k.placement.rotation = detail::cast_matrix<To>(j.placement.rotation);
    k.placement.translation = detail::cast_matrix<To>(j.placement.translation);
    k.axis = detail::cast_matrix<To>(j.axis);
    k.coordinate = j.coordinate;
    r.joints.push_back(std::move(k));
  }
  for (const auto& b : bodies) {
    Inertia<To> c;
    c.mass = scalar_cast<To>(b.mass);
    c.first_moment = detail::cast_matrix<To>(b.first_moment);
    c.rotational = detail::cast_matrix<To>(b.rotational);
    r.bodies.push_back(std::move(c));
  }
  r.gravity = detail::cast_matrix<To>(gravity);
  return r;
}

}  // namespace fbv
