// What the fuzzing harnesses (tests/fuzz/*_fuzz.cpp) and the CLI corpus test share: the source
// tree, scratch folders holding the files the shipped models name, the model file a fuzzed URDF
// is loaded under, and the rule that an input may be refused only with an InputError.
#pragma once

#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fbv/io/input_error.hpp"
#include "fbv/model/urdf_reader.hpp"

namespace fbv::fuzz {

inline std::filesystem::path source_dir() {
  if (const char* dir = std::getenv("FBV_SOURCE_DIR")) return dir;
  return FBV_FUZZ_SOURCE_DIR;
}

// A fresh folder under the temp dir (left behind: a harness runs until the process ends), made
// the working folder and returned as ".": the paths a harness passes, which error messages
// quote, are then the same in every run. With the folder's random name in them, libFuzzer's
// comparison tracing saw different bytes in each run, and one seed tried different inputs.
inline std::filesystem::path scratch_folder() {
  std::string pattern = (std::filesystem::temp_directory_path() / "fbv-fuzz-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
  std::filesystem::current_path(pattern);
  return ".";
}

// Copies the URDFs and the suspension file of models/ into `dir`, so that a model file written
// there (fuzzed, or a shipped one) finds the files it names.
inline void copy_model_files(const std::filesystem::path& dir) {
  for (const char* f : {"planar/planar.urdf", "rover/robot_controlsim_v3.urdf", "rover/suspension_8legs.yaml"})
    std::filesystem::copy_file(source_dir() / "models" / f, dir / std::filesystem::path(f).filename());
}

inline std::filesystem::path model_folder() {
  const std::filesystem::path dir = scratch_folder();
  copy_model_files(dir);
  return dir;
}

inline std::filesystem::path write_file(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  return file;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A model file for loading a fuzzed URDF through the model loader: a vertical spring below the
// URDF's root link and every moving joint active on [-1, 1]; nothing when there is no moving
// joint or a joint's name would need quoting in YAML.
inline std::optional<std::string> model_for_urdf(const UrdfRobot& robot, const std::string& urdf_file) {
  std::string active;
  for (const auto& j : robot.joints) {
    if (j.kind == UrdfJoint::Kind::kFixed) continue;
    for (const char c : j.name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return std::nullopt;
    active += "  - {name: " + j.name + ", range: [-1, 1]}\n";
  }
  if (active.empty()) return std::nullopt;
  return "urdf: " + urdf_file + "\npassive:\n  - {name: fuzz_z, type: prismatic, axis: [0, 0, 1], range: [-0.1, 0.1]}\n" +
         "active:\n" + active + "gravity: [0, 0, -9.81]\npreload: {cancel_weight: [fuzz_z]}\n" +
         "suspension: {stiffness: [[\"1000\"]], damping: [[\"100\"]]}\n";
}

// Runs `load`: an InputError is a refused input, any other exception escapes and fails the run.
template <class F>
void refused_or_loaded(F&& load) {
  try {
    load();
  } catch (const InputError&) {
  }
}

}  // namespace fbv::fuzz
