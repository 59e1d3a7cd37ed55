// Running the built fbverify binary from a test, and the shape of its bad-input answer.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "fbv/exit_codes.hpp"
#include "model/test_models.hpp"

namespace fbv::test {

struct Run {
  int exit_code = -1;
  std::string out, err;
};

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// Runs `fbverify <arguments>` with stdout and stderr captured in files of `dir`.
inline Run run_fbverify(const ScratchDir& dir, const std::string& arguments) {
  const auto out = dir.path() / "stdout.txt", err = dir.path() / "stderr.txt";
  const std::string command = quoted(FBV_BINARY) + " " + arguments + " >" + quoted(out) + " 2>" + quoted(err);
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_all(out);
  r.err = read_all(err);
  return r;
}

// exit code 3, nothing on stdout, one line on stderr containing `where` (the file, and its line
// when there is one) and then `says`.
inline void expect_bad_input(const Run& r, const std::string& where, std::string_view says) {
  EXPECT_EQ(r.exit_code, exit_code::kBadInput) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected one line: " << r.err;
  const auto at = r.err.find(where);
  EXPECT_NE(at, std::string::npos) << "expected '" << where << "' in: " << r.err;
  EXPECT_NE(r.err.find(says, at), std::string::npos) << "expected '" << says << "' in: " << r.err;
}

}  // namespace fbv::test
