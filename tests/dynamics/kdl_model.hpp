// The same rigid-body model as an Orocos KDL tree or chain (the reference implementation).
#pragma once

#include <kdl/chain.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <stdexcept>
#include <string>

#include "fbv/model/rigid_body_model.hpp"

namespace fbv::test {

inline KDL::Vector to_kdl(const Eigen::Vector3d& v) { return KDL::Vector(v[0], v[1], v[2]); }

inline std::string segment_name(int i) { return i < 0 ? "world" : "body" + std::to_string(i); }

// KDL's segment i: a joint about (or along) R0 a through t0, both in the parent's frame, then
// the tip frame (R0, t0), so that its pose at q is (R0 Rot(a, q), t0) like fbv's body frame;
// its inertia is given in the tip frame, i.e. fbv's body frame.
inline KDL::Segment to_kdl_segment(const ModelTpl<double>& model, int i) {
  const auto& joint = model.joints[i];
  const auto& body = model.bodies[i];
  const Eigen::Matrix3d& r0 = joint.placement.rotation;
  const KDL::Frame tip(KDL::Rotation(r0(0, 0), r0(0, 1), r0(0, 2), r0(1, 0), r0(1, 1), r0(1, 2),
                                     r0(2, 0), r0(2, 1), r0(2, 2)),
                       to_kdl(joint.placement.translation));
  const KDL::Joint kdl_joint(
      joint.name, to_kdl(joint.placement.translation), to_kdl(r0 * joint.axis),
      joint.type == JointType::kPrismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
  const Eigen::Matrix3d i_c = rotational_about_com(body);
  const KDL::RigidBodyInertia inertia(
      body.mass, to_kdl(centre_of_mass(body)),
      KDL::RotationalInertia(i_c(0, 0), i_c(1, 1), i_c(2, 2), i_c(0, 1), i_c(0, 2), i_c(1, 2)));
  return KDL::Segment(segment_name(i), kdl_joint, tip, inertia);
}

// Segments are added in joint order, so KDL's joint index i is fbv's joint i (coordinate
// model.joints[i].coordinate).
inline KDL::Tree to_kdl_tree(const ModelTpl<double>& model) {
  KDL::Tree tree(segment_name(-1));
  for (int i = 0; i < model.nq(); ++i)
    if (!tree.addSegment(to_kdl_segment(model, i), segment_name(model.joints[i].parent)))
      throw std::logic_error("to_kdl_tree: addSegment failed");
  return tree;
}

inline KDL::Chain to_kdl_chain(const ModelTpl<double>& model) {
  KDL::Chain chain;
  for (int i = 0; i < model.nq(); ++i) {
    if (model.joints[i].parent != i - 1) throw std::invalid_argument("to_kdl_chain: not a chain");
    chain.addSegment(to_kdl_segment(model, i));
  }
  return chain;
}

// fbv's q (indexed by coordinate) in KDL's joint order, and back.
inline KDL::JntArray to_kdl_joints(const ModelTpl<double>& model, const Eigen::VectorXd& x) {
  KDL::JntArray r(model.nq());
  for (int i = 0; i < model.nq(); ++i) r(i) = x[model.joints[i].coordinate];
  return r;
}
inline Eigen::VectorXd from_kdl_joints(const ModelTpl<double>& model, const KDL::JntArray& x) {
  Eigen::VectorXd r(model.nq());
  for (int i = 0; i < model.nq(); ++i) r[model.joints[i].coordinate] = x(i);
  return r;
}

}  // namespace fbv::test
