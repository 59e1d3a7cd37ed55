// A robot model as a MuJoCo MJCF document: an independent engine's view of the same rigid-body
// model (tests use it as an oracle of H and C(x,xd)xd + g; users can simulate certified gains
// in it). What is exported is fbverify's own rigid model robot.rigid at the midpoints of its
// enclosures: passive joints (slide/hinge) from the world down, then the arm, with fixed and
// locked URDF joints already merged into rigid bodies, inertias at each body's COM (as
// principal moments and axes, computed here to full precision), gravity.
// No meshes and no geoms (so no contacts), joint damping, armature, friction and springs zero
// and no joint limits: the suspension K_s, B_s and the controller are the user's to add as
// forces. MuJoCo qpos/qvel order is the body tree's; match coordinates by joint name.
#pragma once

#include <string>

#include "fbv/model/robot_model.hpp"

namespace fbv {

// MuJoCo refuses moving bodies whose mass or principal moments of inertia are not positive
// ("mass and inertia of moving bodies must be larger than mjMINVAL", "inertia must have
// positive eigenvalues"). Massless bodies (the virtual bodies between passive joints, massless
// URDF links) get this mass, and every principal moment below the minimum is raised to it. The
// effect on H, g and C(x,xd)xd is of the order of these values times (1 + lever arm)^2, i.e.
// ~1e-9 absolute: negligible against the real masses (kg) and inertias it sits next to.
inline constexpr double kMjcfMinimumMass = 1e-9;     // kg
inline constexpr double kMjcfMinimumInertia = 1e-9;  // kg m^2

// The rigid model exactly as export_mjcf writes it: robot.rigid.cast<double>() with the
// minimum mass and inertia above applied.
ModelTpl<double> mjcf_rigid_model(const RobotModel& robot);

// The MJCF document (<mujoco model=...>), with <option integrator="RK4" timestep="0.001">.
std::string export_mjcf(const RobotModel& robot);

}  // namespace fbv
