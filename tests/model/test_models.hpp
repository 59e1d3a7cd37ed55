// Shared helpers of the model-layer tests (tests/model, tests/cli): where the shipped models
// are, random states in a model's domain, and scratch folders for hand-written bad inputs.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <string_view>

#include "dynamics/boxes.hpp"  // relative_error, encloses
#include "fbv/model/robot_model.hpp"

namespace fbv::test {

// The repository root: ctest sets FBV_SOURCE_DIR; a test binary run by hand falls back to the
// tree this file is in.
inline std::filesystem::path source_dir() {
  if (const char* dir = std::getenv("FBV_SOURCE_DIR")) return dir;
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
}

inline std::filesystem::path shipped_model(const std::string& relative) {
  return source_dir() / "models" / relative;
}

// Prints and records the worst relative error of a comparison, so reports can quote it.
inline void report_worst(const std::string& what, double worst) {
  std::cout << "[ worst    ] " << what << ": " << worst << "\n";
  ::testing::Test::RecordProperty(what, std::to_string(worst));
}

// Draws states uniformly in a model's domain D and velocities in [-scale, scale]: the closed
// forms and the oracles must agree everywhere the tool makes claims, not only near zero.
class StateSampler {
 public:
  StateSampler(const RobotModel& robot, std::uint64_t seed) : robot_(robot), rng_(seed) {}

  Eigen::VectorXd state() {
    Eigen::VectorXd x(robot_.nq());
    for (int i = 0; i < robot_.nq(); ++i)
      x[i] = uniform(robot_.coordinates[i].range.lower(), robot_.coordinates[i].range.upper());
    return x;
  }
  Eigen::VectorXd velocity(double scale) {
    Eigen::VectorXd v(robot_.nq());
    for (int i = 0; i < robot_.nq(); ++i) v[i] = uniform(-scale, scale);
    return v;
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  const RobotModel& robot_;
  std::mt19937_64 rng_;
};

// A fresh folder under the system temp dir, removed with everything in it at scope exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "fbv-model-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::filesystem::path write(const std::string& name, std::string_view text) const {
    const std::filesystem::path file = path_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A file's bytes ("" when it cannot be read: the assertions on its content then fail).
inline std::string read_all(const std::filesystem::path& file) {
  std::ostringstream s;
  s << std::ifstream(file, std::ios::binary).rdbuf();
  return s.str();
}

// `text` with its only occurrence of `from` replaced by `to` (a test's one deliberate defect;
// failing loudly if the base text changed and the defect would silently not be there).
inline std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the base text";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' occurs twice";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `needle` in `text`.
inline int line_of(std::string_view text, std::string_view needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "'" << needle << "' not in the text";
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// A small valid model (two passive coordinates, one active and one locked joint, inline
// suspension) that the error tests break in exactly one place each.
inline constexpr std::string_view kTinyUrdf = R"urdf(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.013"/>
    </inertial>
  </link>
  <link name="hand">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="wrist" type="continuous">
    <parent link="arm"/>
    <child link="hand"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
)urdf";

inline constexpr std::string_view kTinyModel = R"yaml(# tiny robot of the error tests
urdf: robot.urdf
passive:
  - {name: z, type: prismatic, axis: [0, 0, 1], range: [-0.1, 0.1]}
  - {name: pitch, type: revolute, axis: [0, 1, 0], range: [-0.5, 0.5]}
active: [shoulder]
locked: {wrist: 0}
gravity: [0, 0, -9.81]
preload: {cancel_weight: [z]}
parameters:
  k: 100
suspension:
  stiffness:
    - ["2*k", "0"]
    - ["0", "k*(1 + pitch^2)"]
  damping:
    - ["10", "0"]
    - ["0", "5"]
)yaml";

// Writes the tiny model (model.yaml, robot.urdf) with the given texts; returns model.yaml.
inline std::filesystem::path write_tiny_model(const ScratchDir& dir, std::string_view model = kTinyModel,
                                              std::string_view urdf = kTinyUrdf) {
  dir.write("robot.urdf", urdf);
  return dir.write("model.yaml", model);
}

}  // namespace fbv::test
