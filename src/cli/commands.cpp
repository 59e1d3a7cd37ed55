#include "cli/commands.hpp"

#include <iostream>

#include "fbv/exit_codes.hpp"

namespace fbv::cli {
namespace {
CommandRunner g_runner;
}

void register_commands(CLI::App& app) {
  register_selftest(app, g_runner);
}

int run_selected(CLI::App& app) {
  if (!g_runner) {
    std::cout << app.help();
    return exit_code::kBadInput;
  }
  return g_runner();
}

}  // namespace fbv::cli
