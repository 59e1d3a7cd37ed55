// The fbverify subcommands. Each command lives in its own cmd_*.cpp and registers itself here.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "fbv/conditions/conditions.hpp"
#include "fbv/constants/constants.hpp"
#include "fbv/certify/sweep.hpp"
#include "fbv/gains/gains.hpp"
#include "fbv/region/region.hpp"
#include "fbv/report/result_file.hpp"

namespace fbv::cli {

using CommandRunner = std::function<int()>;

// Registers every command and the options common to all (`--strict`).
void register_commands(CLI::App& app);
// Runs the command the user selected; returns the process exit code.
int run_selected(CLI::App& app);

// Runs a command body, mapping input errors to exit code 3 with a one-line message.
int guarded(const std::function<int()>& body);

// Checks of numeric options whose messages say what the option expects ("--max-boxes: expects a
// whole number >= 1 (boxes per constant), not 'nan'"); nan and inf are refused, which CLI11's
// PositiveNumber is not (every comparison with nan is false). `what` names the quantity.
CLI::Validator positive_number(const std::string& what);
CLI::Validator non_negative_number(const std::string& what);
// `max`: what the option's type holds (a larger number is refused with the same message).
CLI::Validator whole_number(std::uint64_t min, std::uint64_t max, const std::string& what);

// The search options shared by `constants`, `certify` and `tune`: --gap, --time-limit,
// --max-boxes, --threads, --quiet (the defaults are the values the struct holds when registered).
struct SearchArgs {
  double gap = 1e-3;
  double time_limit = 0;  // seconds per constant; 0: none
  std::size_t max_boxes = ConstantsOptions{}.max_boxes;  // per constant: a budget that does not
                                                         // depend on the machine's load
  int threads = 0;
  bool quiet = false;
};
void add_search_options(CLI::App* cmd, SearchArgs& args);
// `json`: the command prints JSON, so no progress line either.
ConstantsOptions constants_options(const SearchArgs& args, bool json);

// What `certify` and `region` start from: the model (--model, else the gains file's `model:`),
// the gains, the certified constants and alpha (the gains file's, else chosen in the range (50)).
struct GainsOnModel {
  RobotModel robot;
  Gains gains;
  ConstantsReport report;
  double alpha = 1.0;
  Interval alpha_enclosure;
  bool alpha_chosen = false;
};
GainsOnModel load_gains_on_model(const std::string& gains_file, const std::string& model_file,
                                 const ConstantsOptions& options);

// The region `simulate --from-region` samples and `govern` governs: read from `region_json`
// (region.json of `region --out`) when given, else computed as `fbverify region` computes it, with
// these slices and the search options.
RegionResult region_of_gains(const std::string& region_json, const std::string& gains_file, const std::string& model_file,
                             const SearchArgs& search, bool json, const std::vector<Slice>& slices);

// The model file loaded as every command loads it: its warnings on stderr (one line each, file
// and line first), or, with `--strict`, the first warning an InputError (exit 3).
RobotModel load_model(const std::filesystem::path& model_file);

// `--constants FILE` of --certify and tune: the constants of FILE that replay on this model
// (reuse_certified_constants), its notes on stderr; none when `file` is empty.
std::vector<CertifiedConstant> reused_constants(const std::string& file, const RobotModel& robot);

// The model a gains file is for: `model_option` (--model) if given, else the file's `model:`.
std::filesystem::path model_of_gains(const std::string& gains_file, const std::string& model_option);

// What a verdict writes, as --certify does (`merge` writes the same): --json-out, --cert,
// --report, --junit, --json. Checked before the search (formats, folders) so that a mistyped
// name does not cost it; written after with the exit code of the verdict (0, 1 or 2).
struct VerdictOutputs {
  std::string json_out, cert, report, junit;
  bool json = false;
};
void add_verdict_output_options(CLI::App* cmd, VerdictOutputs& out);
void check_verdict_outputs(const VerdictOutputs& out);
int write_verdict_outputs(const GainsVerdict& v, const Gains& gains, const RobotModel& robot,
                          const report::ResultSearch& search, const VerdictOutputs& out);

// One registration per command file.
void register_selftest(CLI::App& app, CommandRunner& runner);
void register_info(CLI::App& app, CommandRunner& runner);
void register_eval(CLI::App& app, CommandRunner& runner);
void register_constants(CLI::App& app, CommandRunner& runner);
void register_certify(CLI::App& app, CommandRunner& runner);
void register_check(CLI::App& app, CommandRunner& runner);
void register_report(CLI::App& app, CommandRunner& runner);
void register_tune(CLI::App& app, CommandRunner& runner);
void register_region(CLI::App& app, CommandRunner& runner);
void register_export_mjcf(CLI::App& app, CommandRunner& runner);
void register_simulate(CLI::App& app, CommandRunner& runner);
void register_shard(CLI::App& app, CommandRunner& runner);
void register_govern(CLI::App& app, CommandRunner& runner);

}  // namespace fbv::cli
