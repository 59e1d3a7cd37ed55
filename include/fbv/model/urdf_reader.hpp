// Reads a URDF file: fbverify checks that the joints make the links one tree, urdfdom validates
// the joint kinds and limits, and the decimal text of every number that enters a bound (origins,
// axes, masses, inertias, limits) is re-read from the XML and enclosed rigorously (urdfdom keeps
// only rounded doubles and turns rpy into a rounded quaternion).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

struct UrdfLink {
  std::string name;
  Inertia<Interval> inertia;  // in the link frame; zero when the link has no <inertial>
  bool has_inertial = false;  // a frame-only link has none (the loader warns if it moves)
  int line = 0;
};

struct UrdfJoint {
  enum class Kind { kRevolute, kContinuous, kPrismatic, kFixed };
  std::string name;
  Kind kind = Kind::kFixed;
  std::string parent, child;
  Placement<Interval> origin;  // joint frame in the parent link frame
  Vector3<Interval> axis;      // unit (normalised enclosure); (1, 0, 0) when absent, as URDF says
  std::optional<Interval> lower, upper;  // <limit> of revolute/prismatic joints
  int line = 0;
};

struct UrdfRobot {
  std::string name;
  std::filesystem::path file;
  std::string root_link;
  std::map<std::string, UrdfLink> links;
  std::vector<UrdfJoint> joints;  // document order
  // link -> the indices in `joints` of the joints it is the parent of, in document order
  std::map<std::string, std::vector<std::size_t>> children;

  const UrdfJoint* joint(const std::string& name) const;
  std::vector<const UrdfJoint*> children_of(const std::string& link) const;
};

// The result is one tree: every link but the root is the child of exactly one joint and is
// reached from the root. Throws InputError naming the file and line: unreadable file, malformed
// XML, XML nested or sized far beyond a URDF, xacro content (`xacro:` elements, `${...}`,
// `$(...)`; at its line, with the command that expands it; an `xmlns:xacro` alone is fine),
// joints naming links that are not declared, a joint from a link to itself, a link with two
// parents, cycles, more than one root, floating/planar/mimic joints, negative mass,
// non-positive-definite inertia, numbers that are not finite decimals.
UrdfRobot read_urdf(const std::filesystem::path& file);

// The smallest principal moment of an inertia tensor (at its midpoint) when it is negative beyond
// the rounding of its decimals, i.e. when the tensor is not physical; nothing otherwise.
std::optional<double> negative_principal_moment(const Matrix3<Interval>& tensor);

// Rotation matrix of URDF roll-pitch-yaw angles: Rz(yaw) * Ry(pitch) * Rx(roll).
Matrix3<Interval> rotation_from_rpy(const Interval& roll, const Interval& pitch, const Interval& yaw);
// Rotation by `angle` about the unit `axis` (Rodrigues).
Matrix3<Interval> rotation_about_axis(const Vector3<Interval>& axis, const Interval& angle);

}  // namespace fbv
