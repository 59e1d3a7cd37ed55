#include "cli/commands.hpp"

#include <iostream>

#include "fbv/certify/conditions.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv::cli {
namespace {
CommandRunner g_runner;
}

void register_commands(CLI::App& app) {
  register_selftest(app, g_runner);
  register_info(app, g_runner);
  register_eval(app, g_runner);
  register_constants(app, g_runner);
  register_certify(app, g_runner);
  register_check(app, g_runner);
  register_region(app, g_runner);
}

int run_selected(CLI::App& app) {
  if (!g_runner) {
    std::cout << app.help();
    return exit_code::kBadInput;
  }
  return g_runner();
}

ConstantsOptions constants_options(double gap, double time_limit, int threads, bool progress) {
  ConstantsOptions o;
  o.relative_gap = gap;
  o.time_limit_seconds = time_limit;
  o.threads = threads;
  o.progress = progress;
  return o;
}

GainsOnModel load_gains_on_model(const std::string& gains_file, const std::string& model_file,
                                 const ConstantsOptions& options) {
  std::filesystem::path model_path = model_file;
  if (model_path.empty()) {
    const auto from_gains = model_path_of_gains(gains_file);
    if (!from_gains)
      throw InputError({gains_file}, "no model: add `model: path/to/model.yaml` to the gains file or pass --model");
    model_path = *from_gains;
  }
  GainsOnModel g{load_robot_model(model_path), {}, {}, 1.0, Interval(1.0), false};
  g.gains = load_gains(gains_file, g.robot);
  if (g.robot.n_passive == 0)
    throw InputError({model_path.string()}, "the model has no passive coordinates: conditions (48)-(50) need a suspension");
  g.report = compute_constants(g.robot, options);
  if (g.gains.alpha) {
    g.alpha = g.gains.alpha->midpoint();
    g.alpha_enclosure = *g.gains.alpha;
  } else {
    g.alpha = choose_alpha(condition_constants(g.report), g.gains).value_or(1.0);
    g.alpha_enclosure = Interval(g.alpha);
    g.alpha_chosen = true;
  }
  return g;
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
