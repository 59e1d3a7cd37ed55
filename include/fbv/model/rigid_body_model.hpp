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

// Inertia of one body in its own frame: mass, centre of mass, rotational inertia about the COM.
template <class S>
struct Inertia {
  S mass = S(0.0);
  Vector3<S> com = Vector3<S>::Zero();
  Matrix3<S> rotational = Matrix3<S>::Zero();
};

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
    c.com = detail::cast_matrix<To>(b.com);
    c.rotational = detail::cast_matrix<To>(b.rotational);
    r.bodies.push_back(std::move(c));
  }
  r.gravity = detail::cast_matrix<To>(gravity);
  return r;
}

}  // namespace fbv
