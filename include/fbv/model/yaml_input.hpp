// Reading YAML input files with errors that name the file, line and column and say what to do.
// Numbers are read from their text and enclosed (never through a double).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "fbv/io/input_error.hpp"
#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

class YamlInput {
 public:
  // Throws InputError if the file cannot be read or is not well-formed YAML.
  explicit YamlInput(const std::filesystem::path& file);

  const YAML::Node& root() const { return root_; }
  const std::filesystem::path& file() const { return file_; }

  SourceLocation location(const YAML::Node& node) const;
  InputError error(const YAML::Node& node, const std::string& message) const;

  YAML::Node require(const YAML::Node& map, const std::string& key) const;
  void require_map(const YAML::Node& node, const std::string& what) const;
  void require_sequence(const YAML::Node& node, const std::string& what) const;
  // Refuses keys outside `allowed` (a misspelt key must not silently become a default).
  void allow_keys(const YAML::Node& map, std::initializer_list<const char*> allowed) const;

  // The text of a mapping's key, which YAML allows to be a mapping or a list itself.
  std::string key(const YAML::Node& key) const;
  std::string text(const YAML::Node& scalar) const;
  // A decimal number, or a constant expression such as "-pi/2", enclosed.
  Interval number(const YAML::Node& scalar, const std::string& what) const;
  // A number, or `[lo, hi]` (the hull of both enclosures).
  Interval number_or_range(const YAML::Node& node, const std::string& what) const;
  // `[lo, hi]` with lo <= hi: returns the outward-rounded interval.
  Interval range(const YAML::Node& node, const std::string& what) const;
  Vector3<Interval> vector3(const YAML::Node& node, const std::string& what) const;
  // A path written relative to this file's folder (absolute paths stay as they are).
  std::filesystem::path relative_path(const YAML::Node& scalar) const;

 private:
  std::filesystem::path file_;
  YAML::Node root_;
};

}  // namespace fbv
