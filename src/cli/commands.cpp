#include "cli/commands.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>

#include "fbv/conditions/conditions.hpp"
#include "fbv/checker/check.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/gains/gains.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/region/region_file.hpp"

namespace fbv::cli {
namespace {
CommandRunner g_runner;
bool g_strict = false;
}  // namespace

void register_commands(CLI::App& app) {
  // Given anywhere on the line (`fbverify info --strict m.yaml`): the subcommands pass the options
  // they do not know to the app.
  app.add_flag("--strict", g_strict, "model warnings (moving links without <inertial>, K_s or B_s not positive "
                                     "definite at rest) are errors (exit 3)");
  app.fallthrough();
  register_selftest(app, g_runner);
  register_info(app, g_runner);
  register_eval(app, g_runner);
  register_constants(app, g_runner);
  register_certify(app, g_runner);
  register_check(app, g_runner);
  register_report(app, g_runner);
  register_tune(app, g_runner);
  register_region(app, g_runner);
  register_export_mjcf(app, g_runner);
  register_simulate(app, g_runner);
  register_shard(app, g_runner);
  register_govern(app, g_runner);
}

int run_selected(CLI::App& app) {
  if (!g_runner) {
    std::cout << app.help();
    return exit_code::kBadInput;
  }
  return g_runner();
}

namespace {

// `expects` describes the accepted values; `accepts` sees the text as a number, when it is one.
CLI::Validator number_check(const std::string& expects, const std::function<bool(const std::string&)>& accepts) {
  return CLI::Validator(
      [expects, accepts](std::string& text) {
        return accepts(text) ? std::string() : "expects " + expects + ", not '" + text + "'";
      },
      expects);
}

std::optional<double> finite_number(const std::string& text) {
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace

CLI::Validator positive_number(const std::string& what) {
  return number_check("a number > 0 (" + what + ")", [](const std::string& t) {
    const auto x = finite_number(t);
    return x && *x > 0;
  });
}

CLI::Validator non_negative_number(const std::string& what) {
  return number_check("a number >= 0 (" + what + ")", [](const std::string& t) {
    const auto x = finite_number(t);
    return x && *x >= 0;
  });
}

CLI::Validator whole_number(std::uint64_t min, std::uint64_t max, const std::string& what) {
  return number_check(fmt::format("a whole number >= {} ({})", min, what), [min, max](const std::string& t) {
    std::uint64_t n = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    return ec == std::errc() && end == t.data() + t.size() && n >= min && n <= max;
  });
}

void add_search_options(CLI::App* cmd, SearchArgs& a) {
  cmd->add_option("--gap", a.gap, fmt::format("target relative gap per constant (default {:g})", a.gap))
      ->check(positive_number("a relative gap"));
  cmd->add_option("--time-limit", a.time_limit,
                  a.time_limit > 0 ? fmt::format("seconds per constant (default {:g}; 0: none)", a.time_limit)
                                   : std::string("seconds per constant (default: none)"))
      ->check(non_negative_number("seconds per constant; 0: none"));
  cmd->add_option("--max-boxes", a.max_boxes,
                  fmt::format("boxes per constant (default {}); the same budget gives the same constants on any "
                              "machine, unlike --time-limit",
                              a.max_boxes))
      ->check(whole_number(1, std::numeric_limits<std::size_t>::max(), "boxes per constant"));
  cmd->add_option("--threads", a.threads, "worker threads (default: all cores)")
      ->check(whole_number(0, std::numeric_limits<int>::max(), "worker threads; 0: all cores"));
  cmd->add_flag("--quiet", a.quiet, "no progress line");
}

std::filesystem::path model_of_gains(const std::string& gains_file, const std::string& model_option) {
  if (!model_option.empty()) return model_option;
  const auto from_gains = model_path_of_gains(gains_file);
  if (!from_gains)
    throw InputError({gains_file}, "no model: add `model: path/to/model.yaml` to the gains file or pass --model");
  return *from_gains;
}

RobotModel load_model(const std::filesystem::path& model_file) {
  RobotModel robot = load_robot_model(model_file, {.strict = g_strict});
  for (const auto& w : robot.warnings) std::cerr << "fbverify: warning: " << w.text() << "\n";
  return robot;
}

std::vector<CertifiedConstant> reused_constants(const std::string& file, const RobotModel& robot) {
  if (file.empty()) return {};
  ReusedConstants r = reuse_certified_constants(file, robot);
  for (const auto& note : r.notes) std::cerr << "fbverify: " << note << "\n";
  return std::move(r.constants);
}

ConstantsOptions constants_options(const SearchArgs& a, bool json) {
  ConstantsOptions o;
  o.relative_gap = a.gap;
  o.time_limit_seconds = a.time_limit;
  o.max_boxes = a.max_boxes;
  o.threads = a.threads;
  o.progress = !a.quiet && !json;
  return o;
}

GainsOnModel load_gains_on_model(const std::string& gains_file, const std::string& model_file,
                                 const ConstantsOptions& options) {
  const std::filesystem::path model_path = model_of_gains(gains_file, model_file);
  GainsOnModel g{load_model(model_path), {}, {}, 1.0, Interval(1.0), false};
  g.gains = load_gains(gains_file, g.robot);
  require_suspension(g.robot);
  g.report = compute_constants(g.robot, options);
  const AlphaOfGains alpha = alpha_of_gains(condition_constants(g.report), g.gains);
  g.alpha = alpha.alpha;
  g.alpha_enclosure = alpha.enclosure;
  g.alpha_chosen = alpha.chosen;
  return g;
}

RegionResult region_of_gains(const std::string& region_json, const std::string& gains_file, const std::string& model_file,
                             const SearchArgs& search, bool json, const std::vector<Slice>& slices) {
  if (!region_json.empty()) return RegionFile::read(region_json);
  const ConstantsOptions copts = constants_options(search, json);
  const GainsOnModel in = load_gains_on_model(gains_file, model_file, copts);
  RegionOptions ro;
  ro.time_limit_seconds = search.time_limit;
  return compute_region(in.robot, in.gains, in.alpha_enclosure, in.report, copts, slices, ro);
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << "fbverify: " << e.what() << "\n";
    return exit_code::kBadInput;
  }
}

}  // namespace fbv::cli
