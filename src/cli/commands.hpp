// The fbverify subcommands. Each command lives in its own cmd_*.cpp and registers itself here.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>

#include "fbv/constants/constants.hpp"

namespace fbv::cli {

using CommandRunner = std::function<int()>;

void register_commands(CLI::App& app);
// Runs the command the user selected; returns the process exit code.
int run_selected(CLI::App& app);

// Runs a command body, mapping input errors to exit code 3 with a one-line message.
int guarded(const std::function<int()>& body);

// The model a gains file is for: `model_option` (--model) if given, else the file's `model:`.
std::filesystem::path model_of_gains(const std::string& gains_file, const std::string& model_option);

// The search options shared by `constants` and `certify`.
ConstantsOptions constants_options(double gap, double time_limit, int threads, bool progress);

// One registration per command file.
void register_selftest(CLI::App& app, CommandRunner& runner);
void register_info(CLI::App& app, CommandRunner& runner);
void register_eval(CLI::App& app, CommandRunner& runner);
void register_constants(CLI::App& app, CommandRunner& runner);
void register_certify(CLI::App& app, CommandRunner& runner);
void register_check(CLI::App& app, CommandRunner& runner);
void register_export_mjcf(CLI::App& app, CommandRunner& runner);
void register_simulate(CLI::App& app, CommandRunner& runner);

}  // namespace fbv::cli
