// A robot as fbverify reasons about it: the rigid-body model (passive coordinates first, then
// the active arm joints), the suspension K_s(x_p), B_s(x_p), the spring preload, and the domain
// D on which every bound is claimed. Loaded from a model file (docs/model-format.md).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fbv/core/interval.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/model/expression.hpp"
#include "fbv/model/payload.hpp"
#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

enum class CoordinateRole { kPassive, kActive };

struct Coordinate {
  std::string name;  // passive joint name from the model file, or the URDF joint name
  CoordinateRole role = CoordinateRole::kActive;
  JointType type = JointType::kRevolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // for display; the model holds the enclosure
  Interval range;   // the domain D along this coordinate (outward-rounded doubles)
  std::string range_source;  // "model file", "URDF limit", "continuous joint: [-pi, pi]"
  // A continuous joint: its range is one period, so every angle is in the domain.
  bool periodic() const { return range_source.rfind("continuous", 0) == 0; }
  // Whether the value lies in the domain D along this coordinate (every angle, if periodic).
  bool admits(double v) const { return periodic() || range.contains(v); }
};

struct LockedJoint {
  std::string name;
  Interval value;
};

// K_s(x_p) and B_s(x_p): n_p x n_p matrices of expressions over the passive coordinates (in
// model order), possibly non-symmetric (quadratic forms only see the symmetric part).
struct Suspension {
  int n = 0;
  std::vector<Expression> stiffness;  // row-major n x n
  std::vector<Expression> damping;    // row-major n x n
  std::filesystem::path file;          // where the entries came from (the model file if inline)
  std::vector<SourceLocation> stiffness_at_source, damping_at_source;  // per entry, for messages

  template <class S>
  MatrixX<S> stiffness_at(std::span<const S> x_p) const {
    return evaluate_matrix(stiffness, x_p);
  }
  template <class S>
  MatrixX<S> damping_at(std::span<const S> x_p) const {
    return evaluate_matrix(damping, x_p);
  }

 private:
  template <class S>
  MatrixX<S> evaluate_matrix(const std::vector<Expression>& entries, std::span<const S> x_p) const {
    MatrixX<S> m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = entries[i * n + j].template evaluate<S>(x_p);
    return m;
  }
};

// Something in a model the theorem can be stated for but that is probably not what the user
// meant (a moving link without mass, a suspension that is no spring or damper at rest): reported
// with its file and line, and refused only by a strict load.
struct ModelWarning {
  SourceLocation where;
  std::string message;
  std::string text() const { return InputError::format(where, message); }
};

struct ModelLoadOptions {
  bool strict = false;  // the first warning is an InputError (`--strict`)
};

// Where the URDF root link sits on the base (`mount:`): its frame in the base frame.
struct Mount {
  Vector3<Interval> xyz, rpy;     // as written (enclosed decimals), for display
  Placement<Interval> placement;  // rotation_from_rpy(rpy), xyz
};

struct RobotModel {
  std::string name;                     // the URDF robot name
  std::filesystem::path model_file;
  std::filesystem::path urdf_file;
  std::vector<std::filesystem::path> input_files;  // every file the model was read from

  Model rigid;                          // coordinates 0..n_passive-1 passive, then active
  std::vector<Coordinate> coordinates;  // in q order
  int n_passive = 0;
  int n_active = 0;
  std::vector<LockedJoint> locked;
  std::map<std::string, Interval> link_masses;  // after merging fixed/locked links, by URDF link
  std::optional<Payload> payload;               // included in `rigid` and total_mass
  // The vehicle body of `base:`, in the base frame (whose origin is the passive joints' pivot;
  // with no `base:`, the URDF root link's frame is that frame): included in `rigid` and
  // total_mass. `mount:` places the URDF root link on it (absent: at the base frame).
  std::optional<Inertia<Interval>> base;
  std::optional<Mount> mount;
  Interval total_mass;

  // Coordinates whose constant weight term the spring preload cancels (docs/method.md, "Preload"):
  // for a translational passive coordinate that moves the whole system, dP_g/dx_i is the
  // constant total weight along its axis; the preload removes exactly that constant.
  std::vector<int> weight_cancelled;
  std::vector<Interval> cancelled_weight;  // the constant removed from g, per entry above

  Suspension suspension;
  std::map<std::string, Interval> parameters;
  std::vector<ModelWarning> warnings;  // in the order the loader found them

  int nq() const { return n_passive + n_active; }
  std::vector<Interval> domain() const;
  int coordinate_index(const std::string& name) const;  // -1 if unknown
};

// Reads a model file. Throws InputError (file, line, what to do) on any problem with the input,
// and on the first warning when options.strict. Errors besides the URDF's own: unknown or
// undeclared joints (all of them in one message, with "did you mean" for close names), a locked
// value outside its joint's limits. Warnings (RobotModel::warnings): moving links without
// <inertial>; K_s or B_s not positive definite at the rest point x_p = 0.
RobotModel load_robot_model(const std::filesystem::path& model_file, const ModelLoadOptions& options = {});

// The robot carrying `payload` instead of its own (same link and placement; e.g. a smaller mass
// range, or one admissible payload as a point range).
RobotModel with_payload(const RobotModel& robot, const Payload& payload);
// The robot carrying exactly one admissible payload of its payload range.
RobotModel at_payload(const RobotModel& robot, const PayloadPoint& point);
// The robot on a passive domain scaled by s about the rest point x_p = 0 (active ranges kept).
RobotModel with_passive_domain_scaled(const RobotModel& robot, double s);

// " name=value" for each x[i], named by coordinate first + i, to `digits` significant digits: the
// configurations that messages and summaries print.
std::string coordinate_values(const RobotModel& robot, const Eigen::VectorXd& x, int first, int digits = 6);

// Throws InputError (file, entry, line, column) if a suspension entry has a partial operation
// (sqrt, log, division, negative power, tan) that may leave its domain over the passive domain
// (Expression::domain_violation): the loader and the domain sweeps call it.
void check_suspension_domain(const RobotModel& robot);

}  // namespace fbv
