// fbverify --certify GAINS (also `fbverify certify GAINS`): the verdict on a gains file.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/certify/certificate.hpp"
#include "fbv/certify/conditions.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/constants_json.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv::cli {
namespace {

struct CertifyArgs {
  std::string gains, model, json_out, cert;
  double gap = 1e-3, time_limit = 30;
  int threads = 0;
  bool json = false, quiet = false;
};

nlohmann::json interval_json(const Interval& x) { return nlohmann::json::array({x.lower(), x.upper()}); }

nlohmann::json result_json(Verdict verdict, double alpha, bool alpha_chosen, const std::vector<ConditionResult>& conditions,
                           const ConstantsReport& report, const Gains& gains) {
  nlohmann::json j;
  j["verdict"] = to_string(verdict);
  j["alpha"] = alpha;
  j["alpha_chosen_by_fbverify"] = alpha_chosen;
  j["conditions"] = nlohmann::json::array();
  for (const auto& r : conditions) {
    nlohmann::json c;
    c["id"] = r.id;
    c["statement"] = r.statement;
    c["holds"] = r.truth == Truth::kHolds ? nlohmann::json(true) : r.truth == Truth::kViolated ? nlohmann::json(false) : nlohmann::json();
    c["truth"] = to_string(r.truth);
    c["decides"] = r.decides;
    c["value"] = interval_json(r.value);
    c["threshold"] = interval_json(r.threshold);
    c["margin"] = interval_json(r.margin);
    if (r.truth != Truth::kHolds && !r.advice.empty()) c["advice"] = r.advice;
    j["conditions"].push_back(c);
  }
  j["constants"] = constants_to_json(report)["constants"];
  j["domain"] = constants_to_json(report)["domain"];
  j["lint"] = nlohmann::json::array();
  for (const auto& l : gains.lint)
    j["lint"].push_back({{"file", l.file}, {"line", l.line}, {"message", l.message},
                         {"severity", l.severity == LintFinding::Severity::kWarning ? "warning" : "note"}});
  return j;
}

void print_screen(Verdict verdict, double alpha, bool chosen, const std::vector<ConditionResult>& conditions,
                  const Gains& gains, const RobotModel& robot) {
  const char* banner = verdict == Verdict::kCertified      ? "CERTIFIED: the PID gains satisfy conditions (45)-(50) on D"
                       : verdict == Verdict::kNotCertified ? "NOT CERTIFIED: a sufficient condition is violated for sure "
                                                             "(this does not prove instability)"
                                                           : "INCONCLUSIVE: some condition is undecided with these bounds";
  std::cout << banner << "\n";
  std::cout << fmt::format("model {} ({} passive, {} active), gains {} ({}), alpha = {:.6g}{}\n\n", robot.name,
                           robot.n_passive, robot.n_active, gains.file.string(), gains.format, alpha,
                           chosen ? " (chosen by fbverify: the gains file gives none)" : "");
  std::cout << fmt::format("{:<11} {:<10} {:>14} {:>14} {:>14}  {}\n", "condition", "verdict", "value", "threshold",
                           "margin", "");
  for (const auto& r : conditions) {
    const bool low_side = r.truth != Truth::kViolated;
    std::cout << fmt::format("({:<9} {:<10} {:>14.6g} {:>14.6g} {:>14.6g}  {}\n", r.id + ")",
                             r.decides ? to_string(r.truth) : "(info)", low_side ? r.value.lower() : r.value.upper(),
                             low_side ? r.threshold.upper() : r.threshold.lower(),
                             low_side ? r.margin.lower() : r.margin.upper(), r.statement);
    if (r.decides && r.truth != Truth::kHolds && !r.advice.empty()) std::cout << "            -> " << r.advice << "\n";
  }
  for (const auto& l : gains.lint)
    std::cout << fmt::format("{}: {}:{}: {}\n", l.severity == LintFinding::Severity::kWarning ? "warning" : "note",
                             l.file, l.line, l.message);
  std::cout << "\nValues are the conservative sides of certified enclosures (margin > 0 proves the condition).\n";
}

int certify(const CertifyArgs& a) {
  const std::filesystem::path model_path = model_of_gains(a.gains, a.model);
  const RobotModel robot = load_robot_model(model_path);
  const Gains gains = load_gains(a.gains, robot);
  if (robot.n_passive == 0)
    throw InputError({model_path.string()}, "the model has no passive coordinates: conditions (48)-(50) need a suspension");
  const ConstantsReport report =
      compute_constants(robot, constants_options(a.gap, a.time_limit, a.threads, !a.quiet && !a.json));
  const ConditionConstants constants = condition_constants(report);
  double alpha;
  bool chosen = false;
  if (gains.alpha) {
    alpha = gains.alpha->midpoint();
  } else {
    alpha = choose_alpha(constants, gains).value_or(1.0);
    chosen = true;
  }
  const Interval alpha_enclosure = gains.alpha ? *gains.alpha : Interval(alpha);
  const auto conditions = evaluate_conditions(constants, gains, alpha_enclosure);
  const Verdict verdict = verdict_of(conditions);
  const nlohmann::json j = result_json(verdict, alpha, chosen, conditions, report, gains);
  if (!a.json_out.empty()) std::ofstream(a.json_out) << j.dump(2) << "\n";
  if (!a.cert.empty())
    std::ofstream(a.cert) << make_certificate({robot, gains, report, alpha_enclosure, chosen, conditions, verdict}, a.cert).dump(1)
                          << "\n";
  if (a.json)
    std::cout << j.dump(2) << "\n";
  else
    print_screen(verdict, alpha, chosen, conditions, gains, robot);
  switch (verdict) {
    case Verdict::kCertified: return exit_code::kSuccess;
    case Verdict::kNotCertified: return exit_code::kNotCertified;
    case Verdict::kInconclusive: return exit_code::kInconclusive;
  }
  return exit_code::kInternal;
}

CertifyArgs g_args;

void add_certify_options(CLI::App* cmd) {
  cmd->add_option("--model", g_args.model, "model file (default: the gains file's `model:`)");
  cmd->add_option("--gap", g_args.gap, "target relative gap per constant (default 1e-3)")->check(CLI::PositiveNumber);
  cmd->add_option("--time-limit", g_args.time_limit, "seconds per constant (default 30; 0: none)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", g_args.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--json-out", g_args.json_out, "also write the JSON result to this file");
  cmd->add_option("--cert", g_args.cert, "write a certificate that `fbverify check` replays");
  cmd->add_flag("--json", g_args.json, "JSON output");
  cmd->add_flag("--quiet", g_args.quiet, "no progress line");
}

}  // namespace

void register_certify(CLI::App& app, CommandRunner& runner) {
  // The documented form is `fbverify --certify GAINS`; `fbverify certify GAINS` is the same.
  auto* top = app.add_option("--certify", g_args.gains, "certify a gains file (fbverify or ROS control YAML)");
  add_certify_options(&app);
  top->each([&runner](const std::string&) { runner = [] { return guarded([] { return certify(g_args); }); }; });
  auto* cmd = app.add_subcommand("certify", "certify a gains file against conditions (45)-(50)");
  cmd->add_option("gains", g_args.gains, "gains file")->required();
  add_certify_options(cmd);
  cmd->callback([&runner] { runner = [] { return guarded([] { return certify(g_args); }); }; });
}

}  // namespace fbv::cli
