// Runs the built fbverify binary (FBV_BINARY) from the CLI tests, output captured.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "model/test_models.hpp"

namespace fbv::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

inline std::string read_all(const std::filesystem::path& file) {
  std::ostringstream s;
  s << std::ifstream(file).rdbuf();
  return s.str();
}

// Runs `fbverify <arguments>` with stdout and stderr captured in files of `dir`.
inline CommandResult run_fbverify(const ScratchDir& dir, const std::string& arguments) {
  const auto out = dir.path() / "stdout.txt", err = dir.path() / "stderr.txt";
  const std::string command = quoted(FBV_BINARY) + " " + arguments + " >" + quoted(out) + " 2>" + quoted(err);
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_all(out);
  r.err = read_all(err);
  return r;
}

}  // namespace fbv::test
