// fbverify constants MODEL: every constant of the paper's conditions, certified over D.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

#include "cli/commands.hpp"
#include "fbv/constants/constants.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/problems/constants_json.hpp"
#include "fbv/constants/estimates.hpp"

namespace fbv::cli {
namespace {

struct ConstantsArgs {
  std::string model;
  SearchArgs search;
  std::vector<std::string> only;
  std::string compare;  // an estimates file, or empty
  bool json = false;
};

std::string witness_text(const CertifiedConstant& c) {
  std::string s;
  for (const auto& [name, v] : c.witness) s += fmt::format("{}{}={:.4g}", s.empty() ? "" : " ", name, v);
  return s;
}

std::vector<std::string> every_constant_name() {
  std::vector<std::string> names;
  for (const ConstantInfo& c : constant_table()) names.emplace_back(c.name);
  return names;
}

int constants(const ConstantsArgs& a) {
  const RobotModel robot = load_model(a.model);
  std::vector<ConstantId> only;
  for (const std::string& name : a.only) only.push_back(*constant_id_of(name));  // --only checked the names
  // Read before the search, so that a bad file fails at once.
  const std::vector<Estimate> estimates = a.compare.empty() ? std::vector<Estimate>{} : read_estimates(a.compare);
  if (!only.empty())
    for (const ConstantId id : constants_needed(estimates))
      if (std::find(only.begin(), only.end(), id) == only.end()) only.push_back(id);
  const ConstantsReport report = compute_constants(robot, constants_options(a.search, a.json), only);
  const std::vector<EstimateComparison> comparisons = compare_estimates(estimates, report, robot);
  if (a.json) {
    nlohmann::json j = constants_to_json(report);
    if (!a.compare.empty()) j["estimates"] = estimates_to_json(comparisons);
    std::cout << j.dump(2) << "\n";
    return exit_code::kSuccess;
  }
  std::cout << fmt::format("{:<20} {:>14} {:>14} {:>9} {:>9} {:>8}  {}\n", "constant", "lower", "upper", "rel.gap",
                           "boxes", "seconds", "witness");
  for (const auto& c : report.constants) {
    std::cout << fmt::format("{:<20} {:>14.8g} {:>14.8g} {:>9.2e} {:>9} {:>8.2f}  {}{}\n", c.name(), c.lower, c.upper,
                             c.relative_gap(), c.boxes, c.seconds, witness_text(c),
                             c.status == bnb::Status::kBudgetExhausted ? "  [budget exhausted]" : "");
    if (!c.valid) std::cout << "    NOT PROVEN: " << c.note << "\n";
  }
  if (!comparisons.empty()) std::cout << fmt::format("\n{:<20} {:>14}  {}\n", "estimate of", "value", "verdict");
  for (const auto& c : comparisons)
    std::cout << fmt::format("{:<20} {:>14}  {}\n", c.estimate.name, c.estimate.text, describe(c.verdict));
  return exit_code::kSuccess;
}

}  // namespace

void register_constants(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("constants", "certify every constant of conditions (45)-(50) over the model's domain");
  static ConstantsArgs args;
  cmd->add_option("model", args.model, "model file (YAML)")->required();
  add_search_options(cmd, args.search);
  cmd->add_option("--only", args.only, "compute only these constants (repeatable; k_x is added when a ball minimum needs it)")
      ->check(CLI::IsMember(every_constant_name()));
  cmd->add_option("--compare", args.compare,
                  "classify estimates (a YAML map from constant names, k or total_mass, to numbers) against the "
                  "enclosures: not a bound, a valid bound, or undecided; the constants it names are computed too");
  cmd->add_flag("--json", args.json, "JSON output");
  cmd->callback([&runner] { runner = [] { return guarded([] { return constants(args); }); }; });
}

}  // namespace fbv::cli
