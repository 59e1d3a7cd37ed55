// The result JSON: written from a verdict, read back into a Result.
#include <cmath>
#include <limits>
#include <sstream>

#include "fbv/bnb/result.hpp"
#include "fbv/conditions/certificate.hpp"
#include "fbv/problems/constants_json.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"
#include "fbv/io/json_file.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/report/result_file.hpp"
#include "fbv/version.hpp"

namespace fbv::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// JSON writes infinities (and NaN) as null: an unbounded side.
double side(const nlohmann::json& x, double if_null) { return x.is_null() ? if_null : x.get<double>(); }

Bounds bounds(const nlohmann::json& j) {
  if (!j.is_array() || j.size() != 2) throw std::invalid_argument("an enclosure is not a [lower, upper] pair");
  return {side(j[0], -kInf), side(j[1], kInf)};
}

template <typename Enum, std::size_t N>
Enum parse_enum(const std::string& text, const Enum (&values)[N], const char* what) {
  for (Enum v : values)
    if (text == to_string(v)) return v;
  throw std::invalid_argument(std::string("unknown ") + what + " '" + text + "'");
}

std::string text_or_empty(const nlohmann::json& j, const char* key) { return j.contains(key) ? j[key].get<std::string>() : ""; }

Result parse(const nlohmann::json& j) {
  if (j.contains("format_version") && j["format_version"].get<int>() > ResultFile::kFormatVersion)
    throw std::invalid_argument("format_version " + std::to_string(j["format_version"].get<int>()) +
                                " is newer than this fbverify's " + std::to_string(ResultFile::kFormatVersion) +
                                ": render it with the fbverify that wrote it");
  Result r;
  r.verdict = parse_enum(j.at("verdict").get<std::string>(),
                         {Verdict::kCertified, Verdict::kNotCertified, Verdict::kInconclusive}, "verdict");
  r.alpha = j.at("alpha").get<double>();
  r.alpha_chosen = j.value("alpha_chosen_by_fbverify", false);
  r.tool_version = text_or_empty(j, "tool_version");
  r.model = text_or_empty(j, "model");
  r.model_file = text_or_empty(j, "model_file");
  r.gains_file = text_or_empty(j, "gains_file");
  if (j.contains("inputs"))
    for (const auto& [file, hash] : j["inputs"].at("sha256").items()) r.sha256.emplace_back(file, hash.get<std::string>());
  if (j.contains("search")) {
    r.relative_gap = j["search"].value("relative_gap", 0.0);
    r.time_limit_seconds = j["search"].value("time_limit_seconds", 0.0);
  }
  for (const auto& c : j.at("conditions")) {
    ConditionRow row;
    row.id = c.at("id").get<std::string>();
    row.statement = c.at("statement").get<std::string>();
    row.truth = parse_enum(c.at("truth").get<std::string>(), {Truth::kHolds, Truth::kViolated, Truth::kUndecided}, "truth");
    row.decides = c.value("decides", true);
    row.value = bounds(c.at("value"));
    row.threshold = bounds(c.at("threshold"));
    row.margin = bounds(c.at("margin"));
    row.advice = text_or_empty(c, "advice");
    if (c.contains("uses")) row.uses = c["uses"].get<std::vector<std::string>>();
    r.conditions.push_back(std::move(row));
  }
  if (j.contains("constants"))
    for (const auto& [name, k] : j["constants"].items()) {
      ConstantRow row;
      row.name = name;
      row.sense = text_or_empty(k, "sense");
      row.status = text_or_empty(k, "status");
      row.note = text_or_empty(k, "note");
      row.enclosure = {side(k.at("lower"), -kInf), side(k.at("upper"), kInf)};
      if (k.contains("witness"))
        for (const auto& [coordinate, v] : k["witness"].items()) row.witness.emplace_back(coordinate, v.get<double>());
      r.constants.push_back(std::move(row));
    }
  if (j.contains("domain"))
    for (const auto& [coordinate, range] : j["domain"].items()) r.domain.emplace_back(coordinate, bounds(range));
  if (j.contains("lint"))
    for (const auto& l : j["lint"])
      r.lint.push_back({text_or_empty(l, "file"), text_or_empty(l, "severity"), text_or_empty(l, "message"), l.value("line", 0)});
  if (j.contains("assumptions")) r.assumptions = j["assumptions"].get<std::vector<std::string>>();
  return r;
}

}  // namespace

std::string LintRow::text() const { return file + ":" + std::to_string(line) + ": " + severity + ": " + message; }

double ConstantRow::relative_gap() const {
  if (std::isinf(enclosure.lower) || std::isinf(enclosure.upper)) return kInf;  // bnb::relative_gap would say 0
  return bnb::relative_gap(enclosure.lower, enclosure.upper);
}

Result ResultFile::from_json(const nlohmann::json& j, const std::string& source) {
  try {
    return parse(j);
  } catch (const std::exception& e) {  // nlohmann's type and key errors, and ours
    throw InputError({source}, std::string("not an fbverify certification result (") + e.what() +
                                   "): write one with `fbverify --certify GAINS --json-out FILE`");
  }
}

Result ResultFile::read(const std::filesystem::path& file) {
  return from_json(read_json_file(file, kMaxCertificateFileBytes, "result file", "the output of `fbverify --certify --json`"),
                   file.string());
}

nlohmann::json ResultFile::to_json(const GainsVerdict& v, const Gains& gains, const RobotModel& robot,
                                   const ResultSearch& search) {
  nlohmann::json j;
  j["format_version"] = kFormatVersion;
  j["verdict"] = to_string(v.verdict);
  j["tool_version"] = kVersion;
  j["model"] = robot.name;
  j["model_file"] = robot.model_file.string();
  j["gains_file"] = gains.file.string();
  for (const auto& f : robot.input_files) j["inputs"]["sha256"][f.string()] = sha256_of_file(f);
  j["inputs"]["sha256"][gains.file.string()] = sha256_of_file(gains.file);
  j["search"] = {{"relative_gap", search.relative_gap},
                 {"time_limit_seconds", search.time_limit_seconds},
                 {"max_boxes", search.max_boxes},
                 {"decide_within_seconds", search.decide_within_seconds},
                 {"refinements", v.refinements}};
  j["assumptions"] = certification_assumptions();
  j["alpha"] = v.alpha;
  j["alpha_chosen_by_fbverify"] = v.alpha_chosen;
  // The range (50) itself, so that a CI gate can place another alpha without parsing advice text.
  j["alpha_range"] = alpha_range_json(v.alpha_range);
  j["conditions"] = nlohmann::json::array();
  for (const auto& r : v.conditions) {
    nlohmann::json c;
    c["id"] = to_string(r.id);
    c["statement"] = r.statement;
    c["holds"] = r.truth == Truth::kHolds ? nlohmann::json(true) : r.truth == Truth::kViolated ? nlohmann::json(false) : nlohmann::json();
    c["truth"] = to_string(r.truth);
    c["decides"] = r.decides;
    c["value"] = interval_json(r.value);
    c["threshold"] = interval_json(r.threshold);
    c["margin"] = interval_json(r.margin);
    if (r.truth != Truth::kHolds && !r.advice.empty()) c["advice"] = r.advice;
    c["uses"] = r.uses;
    j["conditions"].push_back(c);
  }
  nlohmann::json constants = constants_to_json(v.report);
  j["constants"] = std::move(constants["constants"]);
  j["domain"] = std::move(constants["domain"]);
  j["lint"] = nlohmann::json::array();
  for (const auto& l : gains.lint)
    j["lint"].push_back({{"file", l.file}, {"line", l.line}, {"message", l.message},
                         {"severity", l.severity == LintFinding::Severity::kWarning ? "warning" : "note"}});
  return j;
}

void ResultFile::write(const nlohmann::json& j, const std::filesystem::path& file) {
  write_output_file(file, j.dump(2) + "\n", "JSON result");
}

nlohmann::json alpha_range_json(const AlphaRange& range) {
  return {{"lower", interval_json(range.lower)},
          {"upper", interval_json(range.upper)},
          {"K_minus_k", interval_json(range.stiffness_room)},
          {"c2_minus_4b", interval_json(range.discriminant)},
          {"proven", range.exists ? nlohmann::json::array({range.lower.upper(), range.upper.lower()}) : nlohmann::json()}};
}

std::vector<std::string> certification_assumptions() {
  return {kTranscendentalAssumption,
          "Quadratic forms use the symmetric part (M + M^T)/2 of the suspension matrices K_s and B_s: the eigenvalue "
          "constants of K_s and B_s are those of their symmetric parts.",
          "The certificate holds on the declared domain only: every constant is a supremum or infimum over the declared "
          "domain D, and nothing is claimed for states outside it."};
}

}  // namespace fbv::report
