// fbverify --certify GAINS (also `fbverify certify GAINS`): the verdict on a gains file.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <optional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/conditions/certificate.hpp"
#include "fbv/conditions/conditions.hpp"
#include "fbv/certify/sweep.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/report/report.hpp"
#include "fbv/report/result_file.hpp"

namespace fbv::cli {
namespace {

struct CertifyArgs {
  std::string gains, model, constants;
  VerdictOutputs out;
  SearchArgs search{.time_limit = 30};
  bool assume_integral = false;
  bool max_payload = false, sweep_domain = false;
  double tolerance = 0;  // of the sweeps; 0: 1% of the range searched
  double sweep_max = 1;  // --sweep-domain searches s in (0, sweep_max]
  double decide_within = 600;  // seconds in all that an inconclusive verdict may be refined for
};

void print_screen(const GainsVerdict& v, const Gains& gains, const RobotModel& robot, double time_limit) {
  const char* banner = v.verdict == Verdict::kCertified      ? "CERTIFIED: the PID gains satisfy conditions (45)-(50) on D"
                       : v.verdict == Verdict::kNotCertified ? "NOT CERTIFIED: a sufficient condition is violated for sure "
                                                             "(this does not prove instability)"
                                                           : "INCONCLUSIVE: some condition is undecided with these bounds";
  std::cout << banner << "\n";
  std::cout << fmt::format("model {} ({} passive, {} active), gains {} ({}), alpha = {:.6g}{}\n\n", robot.name,
                           robot.n_passive, robot.n_active, gains.file.string(), gains.format, v.alpha,
                           v.alpha_chosen ? " (chosen by fbverify: the gains file gives none)" : "");
  std::cout << fmt::format("{:<11} {:<10} {:>14} {:>14} {:>14}  {}\n", "condition", "verdict", "value", "threshold",
                           "margin", "");
  for (const auto& r : v.conditions) {
    const bool low_side = r.truth != Truth::kViolated;
    std::cout << fmt::format("({:<9} {:<10} {:>14.6g} {:>14.6g} {:>14.6g}  {}\n", std::string(to_string(r.id)) + ")",
                             r.decides ? to_string(r.truth) : "(info)", low_side ? r.value.lower() : r.value.upper(),
                             low_side ? r.threshold.upper() : r.threshold.lower(),
                             low_side ? r.margin.lower() : r.margin.upper(), r.statement);
    if (r.decides && r.truth != Truth::kHolds && !r.advice.empty()) std::cout << "            -> " << r.advice << "\n";
  }
  for (const auto& l : gains.lint)
    std::cout << fmt::format("{}: {}:{}: {}\n", l.severity == LintFinding::Severity::kWarning ? "warning" : "note",
                             l.file, l.line, l.message);
  std::cout << "\nValues are the conservative sides of certified enclosures (margin > 0 proves the condition).\n";
  double limit = time_limit;
  for (const auto& ids : v.refinements)
    std::cout << fmt::format("Refined: {} searched again for {:g} s each.\n", fmt::join(names_of(ids), ", "), limit *= 2);
}

ConstantsOptions options_of(const CertifyArgs& a) { return constants_options(a.search, a.out.json); }

// --max-payload and --sweep-domain (fbv/certify/sweep.hpp).
int sweep(const RobotModel& robot, const Gains& gains, const CertifyArgs& a) {
  if (a.max_payload && a.sweep_domain) throw InputError({"--max-payload"}, "give --max-payload or --sweep-domain, not both");
  const ParameterSweep sweep = parameter_sweep(
      robot, a.max_payload ? SweptParameter::kPayloadMass : SweptParameter::kDomainScale, a.sweep_max, a.tolerance);
  const ParameterSweepResult r = sweep_certification(robot, gains, sweep, options_of(a), [&](const SweepStep& s) {
    if (!a.out.json)
      std::cout << fmt::format("{} = {:<10.6g} {:<14} ({:.0f} s)  {}\n", sweep.what(), s.value, to_string(s.verdict),
                               s.seconds, s.limited_by)
                << std::flush;
  });
  const SweepResult& steps = r.sweep;
  if (a.out.json)
    std::cout << sweep_json(sweep, r).dump(2) << "\n";
  else if (!steps.certified)
    std::cout << fmt::format("\nNo tested {} certifies (down to {:.6g}); limited by {}. {:.0f} s.\n", sweep.what(),
                             steps.first_failing, r.limited_by, r.seconds);
  else if (r.all_certified)
    std::cout << fmt::format("\nCERTIFIED over the whole range searched: {} = {:.6g}. {:.0f} s.\n", sweep.what(), sweep.hi,
                             r.seconds);
  else
    std::cout << fmt::format("\nLargest certified {}: {:.6g} (not certified at {:.6g}: {}). {:.0f} s.\n", sweep.what(),
                             *steps.certified, steps.first_failing, r.limited_by, r.seconds);
  return steps.certified ? exit_code::kSuccess : exit_code::kNotCertified;
}

int certify(const CertifyArgs& a) {
  check_verdict_outputs(a.out);
  const std::filesystem::path model_path = model_of_gains(a.gains, a.model);
  const RobotModel robot = load_model(model_path);
  const Gains gains = load_gains(a.gains, robot, {.assume_integral = a.assume_integral});
  require_suspension(robot);
  if (a.max_payload || a.sweep_domain) {
    if (!a.constants.empty())
      throw InputError({a.constants}, "--constants reuses the constants of one model; a sweep certifies a different one at each step");
    return sweep(robot, gains, a);
  }
  // A box budget alone (--time-limit 0) gives the same verdict on every machine: not refined.
  // Replayed constants are what the certificate proved: taken as they are, never refined.
  const double decide_within = a.constants.empty() && a.search.time_limit > 0 ? a.decide_within : 0.0;
  const GainsVerdict o = certify_gains(robot, gains, options_of(a), reused_constants(a.constants, robot), decide_within);
  return write_verdict_outputs(o, gains, robot, {a.search.gap, a.search.time_limit, a.search.max_boxes, decide_within}, a.out);
}

}  // namespace

void check_verdict_outputs(const VerdictOutputs& out) {
  for (const std::string& file : {out.json_out, out.cert, out.report, out.junit})
    if (!file.empty()) require_output_folder_of(file);
  if (!out.report.empty() && report::format_of(out.report) == report::Format::kJunit)
    throw InputError({out.report}, "--report writes .md or .html; use --junit for JUnit XML");
  if (!out.junit.empty() && report::format_of(out.junit) != report::Format::kJunit)
    throw InputError({out.junit}, "--junit writes JUnit XML: name the file .xml");
}

int write_verdict_outputs(const GainsVerdict& v, const Gains& gains, const RobotModel& robot,
                          const report::ResultSearch& search, const VerdictOutputs& out) {
  const nlohmann::json j = report::ResultFile::to_json(v, gains, robot, search);
  if (!out.json_out.empty()) report::ResultFile::write(j, out.json_out);
  for (const auto& file : {out.report, out.junit})
    if (!file.empty()) report::write_report(file, report::ResultFile::from_json(j, "the result"));
  if (!out.cert.empty())
    CertificateFile::write(
        make_certificate({robot, gains, v.report, v.alpha_enclosure, v.alpha_chosen, v.conditions, v.verdict}, out.cert), out.cert);
  if (out.json)
    std::cout << j.dump(2) << "\n";
  else
    print_screen(v, gains, robot, search.time_limit_seconds);
  switch (v.verdict) {
    case Verdict::kCertified: return exit_code::kSuccess;
    case Verdict::kNotCertified: return exit_code::kNotCertified;
    case Verdict::kInconclusive: return exit_code::kInconclusive;
  }
  return exit_code::kInternal;
}

namespace {

CertifyArgs g_args;

void add_certify_options(CLI::App* cmd) {
  cmd->add_option("--model", g_args.model, "model file (default: the gains file's `model:`)");
  add_search_options(cmd, g_args.search);
  cmd->add_option("--constants", g_args.constants,
                  "reuse the constants a certificate (--cert) proves for this model, each replayed instead of searched");
  add_verdict_output_options(cmd, g_args.out);
  cmd->add_flag("--assume-integral", g_args.assume_integral,
                "where a ROS file clamps the integral term to 0 (a PD runs), certify the PID of its `i:` values instead");
  cmd->add_flag("--max-payload", g_args.max_payload, "largest payload mass upper end that certifies (bisection)");
  cmd->add_flag("--sweep-domain", g_args.sweep_domain, "largest scale of the passive box that certifies (bisection)");
  cmd->add_option("--tolerance", g_args.tolerance, "bisection tolerance of the sweeps (default: 1% of the range)")
      ->check(positive_number("the bisection tolerance, in the swept quantity's unit"));
  cmd->add_option("--decide-within", g_args.decide_within,
                  "an inconclusive verdict of a time-limited search is refined (the constants it hangs on searched "
                  "again, twice as long each round) for up to this many seconds in all (default 600; 0: never)")
      ->check(non_negative_number("seconds"));
  cmd->add_option("--sweep-max", g_args.sweep_max, "--sweep-domain searches s in (0, this] (default 1)")
      ->check(positive_number("the largest scale of the passive box"));
}

}  // namespace

void add_verdict_output_options(CLI::App* cmd, VerdictOutputs& out) {
  cmd->add_option("--json-out", out.json_out, "also write the JSON result to this file");
  cmd->add_option("--cert", out.cert, "write a certificate that `fbverify check` replays");
  cmd->add_option("--report", out.report, "write a report: FILE.md (Markdown) or FILE.html (one self-contained page)");
  cmd->add_option("--junit", out.junit, "write the conditions as JUnit XML test cases (FILE.xml) for CI");
  cmd->add_flag("--json", out.json, "JSON output");
}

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
