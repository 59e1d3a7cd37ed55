// Bad input through the fbverify binary: exit code 3 and exactly one line on stderr that names
// the offending file, for a few classes of model-layer errors (tests/model/model_errors_test.cpp
// checks every class at the library level).
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "cli/run_fbverify.hpp"
#include "fbv/exit_codes.hpp"

namespace fbv::test {
namespace {

// exit code 3, nothing on stdout, one line on stderr containing `where` (the file, and its line
// when there is one) and then `says`.
void expect_bad_input(const CommandResult& r, const std::string& where, std::string_view says) {
  EXPECT_EQ(r.exit_code, exit_code::kBadInput) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "expected one line: " << r.err;
  const auto at = r.err.find(where);
  EXPECT_NE(at, std::string::npos) << "expected '" << where << "' in: " << r.err;
  EXPECT_NE(r.err.find(says, at), std::string::npos) << "expected '" << says << "' in: " << r.err;
}

// The tiny model with one defect in the model file (or, with `in_urdf`, in the URDF), run
// through `command`; the error must name the broken file at its line `at`.
void expect_cli_error(const std::string& command, bool in_urdf, std::string_view from, std::string_view to,
                      std::string_view at, std::string_view says) {
  const ScratchDir dir;
  const std::string text = replaced(std::string(in_urdf ? kTinyUrdf : kTinyModel), from, to);
  const auto model = in_urdf ? write_tiny_model(dir, kTinyModel, text) : write_tiny_model(dir, text);
  const auto broken = in_urdf ? dir.path() / "robot.urdf" : model;
  expect_bad_input(run_fbverify(dir, command + " " + quoted(model)),
                   broken.string() + ":" + std::to_string(line_of(text, at)) + ":", says);
}

TEST(CliErrors, UnreadableFile) {
  const ScratchDir dir;
  const auto missing = dir.path() / "missing.yaml";
  expect_bad_input(run_fbverify(dir, "info " + quoted(missing)), missing.string() + ": ", "cannot read");
}

TEST(CliErrors, MalformedYaml) {
  expect_cli_error("info", false, "active: [shoulder]", "active: [shoulder", "locked:", "malformed YAML");
}

TEST(CliErrors, XacroFile) {
  expect_cli_error("eval", true, "<robot name=\"tiny\">",
                   "<robot name=\"tiny\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">", "<robot",
                   "`xacro robot.urdf > robot.expanded.urdf`");
}

TEST(CliErrors, NegativeMass) {
  expect_cli_error("eval", true, "<mass value=\"1.0\"/>", "<mass value=\"-1.0\"/>", "value=\"-1.0\"",
                   "negative mass");
}

TEST(CliErrors, NonFiniteNumberInUrdf) {
  expect_cli_error("info", true, "<mass value=\"1.0\"/>", "<mass value=\"1e999\"/>", "1e999", "finite");
}

TEST(CliErrors, UnknownSymbolInSuspensionExpression) {
  expect_cli_error("eval", false, "k*(1 + pitch^2)", "k*(1 + pich^2)", "pich", "pich");
}

}  // namespace
}  // namespace fbv::test
