#include "cli/commands.hpp"

#include <iostream>

#include "fbv/certify/gains.hpp"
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
  register_export_mjcf(app, g_runner);
  register_simulate(app, g_runner);
}

int run_selected(CLI::App& app) {
  if (!g_runner) {
    std::cout << app.help();
    return exit_code::kBadInput;
  }
  return g_runner();
}

std::filesystem::path model_of_gains(const std::string& gains_file, const std::string& model_option) {
  if (!model_option.empty()) return model_option;
  const auto from_gains = model_path_of_gains(gains_file);
  if (!from_gains)
    throw InputError({gains_file}, "no model: add `model: path/to/model.yaml` to the gains file or pass --model");
  return *from_gains;
}

ConstantsOptions constants_options(double gap, double time_limit, int threads, bool progress) {
  ConstantsOptions o;
  o.relative_gap = gap;
  o.time_limit_seconds = time_limit;
  o.threads = threads;
  o.progress = progress;
  return o;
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
