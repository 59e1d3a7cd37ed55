// fbverify constants MODEL: every constant of the paper's conditions, certified over D.
#include <fmt/format.h>

#include <iostream>

#include "cli/commands.hpp"
#include "fbv/constants/constants.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/constants_json.hpp"

namespace fbv::cli {
namespace {

struct ConstantsArgs {
  std::string model;
  double gap = 1e-3;
  double time_limit = 0;
  int threads = 0;
  bool json = false, quiet = false;
};

std::string witness_text(const CertifiedConstant& c) {
  std::string s;
  for (const auto& [name, v] : c.witness) s += fmt::format("{}{}={:.4g}", s.empty() ? "" : " ", name, v);
  return s;
}

int constants(const ConstantsArgs& a) {
  const RobotModel robot = load_robot_model(a.model);
  const ConstantsReport report =
      compute_constants(robot, constants_options(a.gap, a.time_limit, a.threads, !a.quiet && !a.json));
  if (a.json) {
    std::cout << constants_to_json(report).dump(2) << "\n";
    return exit_code::kSuccess;
  }
  std::cout << fmt::format("{:<20} {:>14} {:>14} {:>9} {:>9} {:>8}  {}\n", "constant", "lower", "upper", "rel.gap",
                           "boxes", "seconds", "witness");
  for (const auto& c : report.constants) {
    std::cout << fmt::format("{:<20} {:>14.8g} {:>14.8g} {:>9.2e} {:>9} {:>8.2f}  {}{}\n", c.name, c.lower, c.upper,
                             c.relative_gap(), c.boxes, c.seconds, witness_text(c),
                             c.status == bnb::Status::kBudgetExhausted ? "  [budget exhausted]" : "");
    if (!c.valid) std::cout << "    NOT PROVEN: " << c.note << "\n";
  }
  return exit_code::kSuccess;
}

}  // namespace

void register_constants(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("constants", "certify every constant of conditions (45)-(50) over the model's domain");
  static ConstantsArgs args;
  cmd->add_option("model", args.model, "model file (YAML)")->required();
  cmd->add_option("--gap", args.gap, "target relative gap per constant (default 1e-3)")->check(CLI::PositiveNumber);
  cmd->add_option("--time-limit", args.time_limit, "seconds per constant (default: none)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", args.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", args.json, "JSON output");
  cmd->add_flag("--quiet", args.quiet, "no progress line");
  cmd->callback([&runner] { runner = [] { return guarded([] { return constants(args); }); }; });
}

}  // namespace fbv::cli
