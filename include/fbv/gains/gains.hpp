// PID gains to certify: from an fbverify gains file, or from a ROS control configuration
// (ROS 1 control_toolbox `pid: {p, i, d, ...}` per controller, ROS 2 `gains: <joint>: {p, i, d}`)
// mapped onto the model's active joints by joint name. Decimals are enclosed rigorously. The
// formats, and which input is an error (InputError) and which loads with a finding
// (LintFinding): docs/gains-format.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fbv/core/eigen.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv {

// Physical gains lie far below this (the rover's K_P is 85 N m/rad). Above it the conditions'
// products (alpha^2 lambda_max(H), K_I/alpha, the Gershgorin sums of the eigenvalue bounds)
// overflow the doubles, and such a bound decides nothing: gains files may not hold larger gains
// or alpha, nor an alpha below its inverse.
inline constexpr double kMaxGainMagnitude = 1e12;

// Something that would make the running controller differ from the certified one, or that the
// user should know about; never silently ignored. Listed in reports.
struct LintFinding {
  std::string file;
  int line = 0;
  std::string message;
  enum class Severity { kNote, kWarning } severity = Severity::kWarning;
};

struct Gains {
  std::filesystem::path file;
  std::string format;                 // "fbverify", "ros1", "ros2"
  std::optional<Interval> alpha;      // absent: fbverify searches the valid alpha range
  IntervalMatrixX K_P, K_I, K_D;      // n_active x n_active, symmetric, in model active order
  std::vector<LintFinding> lint;
  // Active joints whose integral term the controller clamps to 0 (a ROS file without
  // `i_clamp`): they run a PD, so K_I is 0 on them, which (45) excludes. Empty with
  // assume_integral, which keeps the `i:` values (the PID the file would run unclamped).
  std::vector<std::string> integral_off;
  bool assume_integral = false;
};

struct GainsOptions {
  // Certify the PID that the `i:` values describe even where the file clamps the integral
  // term to 0 (`--assume-integral`); the default is the controller that runs.
  bool assume_integral = false;
};

// The `model:` path of an fbverify gains file, resolved relative to the gains file; nullopt
// when there is none (ROS files never have one). Throws InputError if the file cannot be read
// or parsed.
std::optional<std::filesystem::path> model_path_of_gains(const std::filesystem::path& gains_file);

// Reads and validates gains for `model`. Throws InputError (file, line, what to do): malformed
// YAML, unknown keys or format, wrong sizes, non-symmetric matrices, NaN/non-finite numbers,
// active joints without gains or with two controllers, controllers of active joints that are not
// position PIDs commanding effort. Matrices that are not positive definite load with a warning.
Gains load_gains(const std::filesystem::path& gains_file, const RobotModel& model, const GainsOptions& options = {});

}  // namespace fbv
