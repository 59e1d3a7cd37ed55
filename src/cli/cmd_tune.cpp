// fbverify tune MODEL: the proven alpha range (50), the lower bounds on lambda_min(K_P) and
// lambda_min(K_D) for an alpha and K_I, and a gains file a safety margin above them.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/conditions/certificate.hpp"
#include "fbv/conditions/conditions.hpp"
#include "fbv/certify/sweep.hpp"
#include "fbv/certify/tune.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/problems/constants_json.hpp"
#include "fbv/gains/gains.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/report/result_file.hpp"
#include "fbv/report/tune_figures.hpp"
#include "fbv/version.hpp"

namespace fbv::cli {
namespace {

struct TuneArgs {
  std::string model, out, cert, figures, constants;
  std::optional<double> alpha, k_I;
  double margin = 0.1;
  SearchArgs search{.time_limit = 30};
  bool json = false;
};

constexpr const char* kAlphaRule =
    "the alpha of the range that maximises the smallest relative margin of (48), (49), (50), to 3 digits";
constexpr const char* kKiRule = "k_I = alpha (alpha^2 lambda_max(H) + k_g): the integral term k_I/alpha takes as much "
                                "of K_P's bound as the proportional part";


nlohmann::json tuning_json(const Tuning& t, const ConstantsReport& report) {
  nlohmann::json j;
  j["alpha_range"] = report::alpha_range_json(t.range);
  j["alpha_range"]["status"] = to_string(t.status);
  if (!t.why.empty()) j["alpha_range"]["why"] = t.why;
  if (t.status == AlphaRangeStatus::kProven) {
    j["alpha"] = {{"value", t.alpha.text}, {"chosen_by_fbverify", t.alpha_chosen}};
    j["k_I"] = {{"value", t.k_I.text}, {"chosen_by_fbverify", t.k_I_chosen}};
    j["bounds"] = {{"lambda_min_K_P", interval_json(t.bounds.K_P)}, {"lambda_min_K_D", interval_json(t.bounds.K_D)}};
    j["margin"] = t.margin;
    j["suggested"] = {{"alpha", t.alpha.text}, {"K_I", t.k_I.text}, {"K_P", t.K_P.text}, {"K_D", t.K_D.text}};
  }
  j["constants"] = constants_to_json(report)["constants"];
  j["domain"] = constants_to_json(report)["domain"];
  return j;
}

void print_screen(const Tuning& t, const RobotModel& robot) {
  std::cout << fmt::format("model {} ({} passive, {} active)\n", robot.name, robot.n_passive, robot.n_active);
  if (t.status != AlphaRangeStatus::kProven) {
    std::cout << (t.status == AlphaRangeStatus::kEmpty ? "NO ALPHA: the range (50) is empty on this domain\n"
                                                       : "ALPHA RANGE NOT PROVEN: (50) is undecided with these bounds\n");
    std::cout << "  " << t.why << "\n";
    if (t.status == AlphaRangeStatus::kEmpty)
      std::cout << "  No PID gains certify on this passive domain: conditions (48)-(50) depend only on the suspension\n"
                   "  and alpha. Declare a smaller passive domain (smaller k_K k_x) in the model file and tune again.\n";
    return;
  }
  std::cout << fmt::format("alpha range (50) proven: {:.6g} < alpha < {:.6g}\n", t.range.lower.upper(),
                           t.range.upper.lower());
  std::cout << fmt::format("alpha = {}{}\n", t.alpha.text, t.alpha_chosen ? fmt::format(" (chosen: {})", kAlphaRule) : "");
  std::cout << fmt::format("K_I   = {} I{}\n\n", t.k_I.text, t.k_I_chosen ? fmt::format(" (chosen: {})", kKiRule) : "");
  std::cout << "proven lower bounds (conservative sides of the enclosures):\n";
  std::cout << fmt::format("  lambda_min(K_P) > {:<12.6g} (46): alpha^2 lambda_max(H) + k_g + k_I/alpha\n",
                           t.bounds.K_P.upper());
  std::cout << fmt::format("  lambda_min(K_D) > {:<12.6g} (47): alpha lambda_max(H)\n\n", t.bounds.K_D.upper());
  std::cout << fmt::format("suggested, {:g}% above each bound (rounded up to 3 digits):\n", 100 * t.margin);
  std::cout << fmt::format("  alpha: {}  K_P: {}  K_I: {}  K_D: {}   (x identity)\n", t.alpha.text, t.K_P.text, t.k_I.text,
                           t.K_D.text);
}

void write_gains(const std::filesystem::path& out, const std::filesystem::path& model, const Tuning& t) {
  const auto dir = std::filesystem::absolute(out).parent_path();
  const std::string model_entry = std::filesystem::absolute(model).lexically_relative(dir).generic_string();
  write_output_file(out, fmt::format(
      "# Suggested by fbverify {} tune: alpha {}, K_I {}; K_P and K_D {:g}% above the proven\n"
      "# lower bounds lambda_min(K_P) > {:.6g} and lambda_min(K_D) > {:.6g} (all x identity).\n"
      "# Check with: fbverify --certify {}\n",
      kVersion, t.alpha_chosen ? "chosen by fbverify" : "as given", t.k_I_chosen ? "chosen by fbverify" : "as given",
      100 * t.margin, t.bounds.K_P.upper(), t.bounds.K_D.upper(), out.generic_string()) +
      fmt::format("model: {}\nalpha: {}\nK_P: {}\nK_I: {}\nK_D: {}\n", model_entry, t.alpha.text, t.K_P.text, t.k_I.text,
                  t.K_D.text), "gains file");
}

// The certificate of the gains file just written, from the constants that tuned it: the same
// search as `--certify OUT` with the same budget, done once.
Verdict write_certificate_of(const TuneArgs& a, const RobotModel& robot, const ConstantsReport& report) {
  const Gains gains = load_gains(a.out, robot);
  const GainsVerdict v = verdict_on_constants(report, gains);
  CertificateFile::write(make_certificate({robot, gains, v.report, v.alpha_enclosure, v.alpha_chosen, v.conditions, v.verdict}, a.cert),
                         a.cert);
  if (!a.json)
    std::cout << fmt::format("wrote {} ({}: {}; replay it: fbverify check {})\n", a.cert, to_string(v.verdict),
                             v.verdict == Verdict::kCertified ? std::string("the suggested gains certify") : limiting_conditions(v.conditions),
                             a.cert);
  return v.verdict;
}

int tune_command(const TuneArgs& a) {
  if (!a.cert.empty() && a.out.empty())
    throw InputError({a.cert}, "--cert certifies the gains file that --out writes: give --out too");
  for (const std::string& file : {a.out, a.cert})
    if (!file.empty()) require_output_folder_of(file);
  if (!a.figures.empty()) create_output_folder(a.figures, "--figures");
  const RobotModel robot = load_model(a.model);
  require_suspension(robot);
  // Only what (45)-(50) read, as --certify: tuning never needs k_C, lambda_min_H, max_norm_g or k_B.
  const ConstantsReport report =
      compute_constants(robot, constants_options(a.search, a.json), constants_the_conditions_use(),
                        reused_constants(a.constants, robot));
  const ConditionConstants constants = condition_constants(report);
  const Tuning t = tune(constants, {a.alpha, a.k_I, a.margin});
  if (a.json)
    std::cout << tuning_json(t, report).dump(2) << "\n";
  else
    print_screen(t, robot);
  if (t.status != AlphaRangeStatus::kProven)
    return t.status == AlphaRangeStatus::kEmpty ? exit_code::kNotCertified : exit_code::kInconclusive;
  if (!a.out.empty()) {
    write_gains(a.out, a.model, t);
    if (!a.json) std::cout << "wrote " << a.out << " (check it: fbverify --certify " << a.out << ")\n";
  }
  const Verdict verdict = a.cert.empty() ? Verdict::kCertified : write_certificate_of(a, robot, report);
  if (!a.figures.empty()) {
    write_tune_figures(constants, t, a.figures);
    if (!a.json) std::cout << "wrote " << a.figures << "/tune-kd.svg, tune-kp.svg and their data (.csv)\n";
  }
  return verdict == Verdict::kCertified ? exit_code::kSuccess
         : verdict == Verdict::kNotCertified ? exit_code::kNotCertified
                                             : exit_code::kInconclusive;
}

}  // namespace

void register_tune(CLI::App& app, CommandRunner& runner) {
  static TuneArgs args;
  auto* cmd = app.add_subcommand("tune", "the alpha range (50), gain bounds from (46)-(47), and a suggested gains file");
  cmd->add_option("model", args.model, "model file (YAML)")->required();
  cmd->add_option("--alpha", args.alpha, "alpha (default: chosen by fbverify inside the range)")->check(positive_number("alpha"));
  cmd->add_option("--ki", args.k_I, "K_I = k_I * identity (default: alpha (alpha^2 lambda_max(H) + k_g))")
      ->check(positive_number("k_I, with K_I = k_I * identity"));
  cmd->add_option("--margin", args.margin, "safety margin above each bound (default 0.1: 10%)")
      ->check(positive_number("the relative margin above each bound"));
  cmd->add_option("--out", args.out, "write the suggested gains file (model: relative to it)");
  cmd->add_option("--cert", args.cert,
                  "also write the certificate of the --out gains file, from the same constants (fbverify check replays it)");
  cmd->add_option("--figures", args.figures, "write tune-kd.svg, tune-kp.svg and their .csv data to this folder");
  add_search_options(cmd, args.search);
  cmd->add_option("--constants", args.constants,
                  "reuse the constants a certificate (--cert) proves for this model, each replayed instead of searched");
  cmd->add_flag("--json", args.json, "JSON output");
  cmd->callback([&runner] { runner = [] { return guarded([] { return tune_command(args); }); }; });
}

}  // namespace fbv::cli
