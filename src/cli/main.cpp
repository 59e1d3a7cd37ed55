// fbverify command line: parses arguments and dispatches to one command per file in src/cli/.
#include <CLI/CLI.hpp>
#include <glog/logging.h>

#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/version.hpp"

int main(int argc, char** argv) {
  // Ceres (the planner of `simulate --planner mpc`) logs through glog, e.g. a trust-region step it
  // recovers from; fbverify's output is its own, so only glog's fatal messages get through.
  FLAGS_minloglevel = google::GLOG_FATAL;
  google::InitGoogleLogging(argv[0]);
  CLI::App app{std::string("fbverify: ") + fbv::kDescription};
  app.set_version_flag("--version", std::string("fbverify ") + fbv::kVersion + " (commit " + fbv::kCommit + ")");
  app.require_subcommand(0, 1);
  fbv::cli::register_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "fbverify: " << e.what() << " (see fbverify --help)\n";
    return fbv::exit_code::kBadInput;
  }
  try {
    return fbv::cli::run_selected(app);
  } catch (const std::exception& e) {
    std::cerr << "fbverify: internal error: " << e.what() << "\n";
    return fbv::exit_code::kInternal;
  }
}
