// Reading the formats fbverify reads strictly (certificates, shard files): each value comes with
// the path of fields that leads to it, and anything unexpected (a missing or unknown field, a
// wrong type, a number that is not an exact hex double) is an InputError naming the file and the
// field, then the format's advice. The format's own reader derives from StrictJsonReader and adds
// its enums and records.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "fbv/core/interval.hpp"

namespace fbv {

struct JsonField {
  const nlohmann::ordered_json& j;
  std::string path;  // e.g. "constants[2].cover", empty at the root
};

class StrictJsonReader {
 public:
  // `advice`: what every message ends with (where the format is documented, what writes it);
  // `unknown_field_note`: what follows "unknown field `k`" (empty: nothing).
  StrictJsonReader(std::filesystem::path file, std::string advice, std::string unknown_field_note = "");

  [[noreturn]] void fail(const std::string& path, const std::string& message) const;
  // An object with exactly these keys.
  void keys(const JsonField& f, std::initializer_list<const char*> expected) const;
  JsonField at(const JsonField& f, const char* key) const;
  JsonField at(const JsonField& f, std::size_t i) const;

  std::string text(const JsonField& f) const;
  bool boolean(const JsonField& f) const;
  const nlohmann::ordered_json& array(const JsonField& f) const;
  std::size_t count(const JsonField& f) const;  // a whole number >= 0
  // An exact double written as a C99 hex float ("0x1.8p+1", "-0x0p+0"), or +-inf; never NaN.
  double number(const JsonField& f) const;
  std::vector<double> numbers(const JsonField& f) const;
  Interval interval(const JsonField& f) const;  // [lower, upper], lower <= upper
  // [{name, value}, ...]: an ordered list of named doubles.
  std::vector<std::pair<std::string, double>> named_values(const JsonField& f) const;

  const std::filesystem::path& file() const { return file_; }
  const std::string& advice() const { return advice_; }

 private:
  std::filesystem::path file_;
  std::string advice_, unknown_field_note_;
};

}  // namespace fbv
