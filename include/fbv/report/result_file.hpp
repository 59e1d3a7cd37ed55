// The result JSON of a certification (`--certify --json`, `--json-out`, read by `fbverify report`):
// its one writer, reader and version (docs/result-format.md). Writing takes the verdict as the
// search made it; reading gives a Result, the plain rows the reports render. Keys added after
// the first release (tool_version, model, files, hashes, search, assumptions, uses,
// format_version) are optional on reading, so older results still render; a result of a newer
// format_version is refused.
#pragma once

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "fbv/conditions/conditions.hpp"
#include "fbv/certify/sweep.hpp"
#include "fbv/gains/gains.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv::report {

// An enclosure read back from JSON, where infinities are written as null.
struct Bounds {
  double lower = 0, upper = 0;
};

struct ConditionRow {
  std::string id, statement, advice;
  Truth truth = Truth::kUndecided;
  bool decides = true;
  Bounds value, threshold, margin;
  std::vector<std::string> uses;  // the constants it depends on
};

struct ConstantRow {
  std::string name, sense, status, note;  // status: gap_reached, budget_exhausted, not_proven
  Bounds enclosure;
  std::vector<std::pair<std::string, double>> witness;
  double relative_gap() const;
};

struct LintRow {
  std::string file, severity, message;
  int line = 0;
  std::string text() const;  // file:line: severity: message
};

struct Result {
  Verdict verdict = Verdict::kInconclusive;
  double alpha = 0;
  bool alpha_chosen = false;
  std::string tool_version, model, model_file, gains_file;
  std::vector<std::pair<std::string, std::string>> sha256;  // input file -> hash
  double relative_gap = 0, time_limit_seconds = 0;           // 0: unknown
  std::vector<ConditionRow> conditions;
  std::vector<ConstantRow> constants;
  std::vector<std::pair<std::string, Bounds>> domain;
  std::vector<LintRow> lint;
  std::vector<std::string> assumptions;
};

// The search a result was computed with, as its `search` object records it.
struct ResultSearch {
  double relative_gap = 0, time_limit_seconds = 0;
  std::size_t max_boxes = 0;
  double decide_within_seconds = 0;
};

class ResultFile {
 public:
  static constexpr int kFormatVersion = 1;
  static nlohmann::json to_json(const GainsVerdict& v, const Gains& gains, const RobotModel& robot,
                                const ResultSearch& search);
  // `source` names the JSON in error messages. Throws InputError when a required key is missing,
  // has the wrong type, or the format_version is newer than this build's.
  static Result from_json(const nlohmann::json& j, const std::string& source);
  // Throws InputError for unreadable, oversized or malformed files and as from_json does.
  static Result read(const std::filesystem::path& file);
  // Throws InputError if the file cannot be written (no partial file is left).
  static void write(const nlohmann::json& j, const std::filesystem::path& file);
};

// The range (50), as the result and `tune --json` give it: the enclosures of its ends (`lower`,
// `upper`), of K - k and c^2 - 4b, and the open interval proven to lie inside it (`proven`, null
// when the range is not certainly non-empty).
nlohmann::json alpha_range_json(const AlphaRange& range);

// What every certificate rests on besides the constants: the transcendental functions, the
// symmetric part in quadratic forms, the declared domain. Written into the result JSON.
std::vector<std::string> certification_assumptions();

}  // namespace fbv::report
