// The fbverify subcommands. Each command lives in its own cmd_*.cpp and registers itself here.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace fbv::cli {

void register_commands(CLI::App& app);
// Runs the command the user selected; returns the process exit code.
int run_selected(CLI::App& app);

// One registration per command file.
using CommandRunner = std::function<int()>;
void register_selftest(CLI::App& app, CommandRunner& runner);

}  // namespace fbv::cli
