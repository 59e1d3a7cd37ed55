// Bad input through the fbverify binary: exit code 3 and exactly one line on stderr that names
// the offending file, for a few classes of model-layer errors (tests/model/model_errors_test.cpp
// checks every class at the library level).
#include <nlohmann/json.hpp>

#include "cli/run_fbverify.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv::test {
namespace {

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
  expect_cli_error("eval", true, "<mass value=\"1.0\"/>", "<mass value=\"${arm_mass}\"/>", "${arm_mass}",
                   "`xacro robot.urdf > robot.expanded.urdf`");
}

// A model warning is printed and the command goes on; `--strict`, before or after the
// command's name, makes it the one-line error of exit 3.
TEST(CliErrors, StrictTurnsModelWarningsIntoErrors) {
  const ScratchDir dir;
  const std::string text = replaced(std::string(kTinyModel), "[\"2*k\", \"0\"]", "[\"-2*k\", \"0\"]");
  const auto model = write_tiny_model(dir, text);
  const std::string where = model.string() + ":" + std::to_string(line_of(text, "-2*k")) + ":";
  const auto warned = run_fbverify(dir, "info " + quoted(model));
  EXPECT_EQ(warned.exit_code, exit_code::kSuccess) << warned.err;
  EXPECT_EQ(warned.err.rfind("fbverify: warning: " + where, 0), 0u) << warned.err;
  EXPECT_NE(warned.err.find("K_s is not positive definite"), std::string::npos) << warned.err;
  expect_bad_input(run_fbverify(dir, "info --strict " + quoted(model)), where, "K_s is not positive definite");
  expect_bad_input(run_fbverify(dir, "--strict info " + quoted(model)), where, "--strict");
  const auto clean = run_fbverify(dir, "info --strict " + quoted(write_tiny_model(dir)));
  EXPECT_EQ(clean.exit_code, exit_code::kSuccess) << clean.err;
  EXPECT_EQ(clean.err, "");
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

// Issue 19 #1, the fuzzer's reproducer: q_A from link R to itself left R and q_A out of
// urdfdom's tree; eval then corrupted the heap and info printed a model without them.
TEST(CliErrors, SelfLoopJointInThePlanarUrdf) {
  const ScratchDir dir;
  const std::string urdf = replaced(read_all(shipped_model("planar/planar.urdf")), "<child link=\"A\"/>", "<child link=\"R\"/>");
  dir.write("planar.urdf", urdf);
  const auto model = dir.write("model.yaml", read_all(shipped_model("planar/model.yaml")));
  const std::string where = (dir.path() / "planar.urdf").string() + ":" + std::to_string(line_of(urdf, "<joint name=\"q_A\"")) + ":";
  for (const char* command : {"eval", "info", "export-mjcf"}) {
    SCOPED_TRACE(command);
    expect_bad_input(run_fbverify(dir, std::string(command) + " " + quoted(model) + (command == std::string("eval") ? " --state q_R=0.3" : "")),
                     where, "the parent and the child are both link 'R'");
  }
  expect_bad_input(run_fbverify(dir, "--certify " + quoted(shipped_model("planar/gains-paper-tuned.yaml")) + " --model " + quoted(model) +
                                         " --max-boxes 50 --time-limit 0"),
                   where, "both link 'R'");
}

// Issue 19 #5: K_D 1e308 made the conditions' bounds NaN (exit 4, no file named).
TEST(CliErrors, GainBeyondThePhysicalCap) {
  const ScratchDir dir;
  const std::string text = "K_P: 100\nK_I: 10\nK_D: 1e308\n";
  const auto gains = dir.write("gains.yaml", text);
  expect_bad_input(run_fbverify(dir, "--certify " + quoted(gains) + " --model " + quoted(shipped_model("planar/model.yaml")) +
                                         " --max-boxes 50 --time-limit 0"),
                   gains.string() + ":3:", "K_D = 1e308 is beyond");
}

// No inf or nan is printed as a result: masses whose sum overflows are refused where the
// overflow shows, by eval at the state and by the constants' proven bounds.
TEST(CliErrors, ModelWhoseNumbersOverflow) {
  const ScratchDir dir;
  const std::string urdf = replaced(replaced(std::string(kTinyUrdf), "<mass value=\"2.0\"/>", "<mass value=\"1.7e308\"/>"),
                                    "<mass value=\"1.0\"/>", "<mass value=\"1.7e308\"/>");
  const auto model = write_tiny_model(dir, kTinyModel, urdf);
  expect_bad_input(run_fbverify(dir, "eval " + quoted(model)), model.string() + ": ", "H is not finite here");
  expect_bad_input(run_fbverify(dir, "eval " + quoted(model) + " --box pitch=0:0.1"), model.string() + ": ", "H is not finite here");
  expect_bad_input(run_fbverify(dir, "constants " + quoted(model) + " --max-boxes 50 --time-limit 0 --quiet"), model.string() + ": ",
                   "the proven bound of lambda_max_H is inf");
  const ScratchDir tiny;
  // C(x, xd) xd of a velocity of 1e300 overflows towards -inf, which rounding upward stops at -DBL_MAX.
  const auto valid = write_tiny_model(tiny);
  expect_bad_input(run_fbverify(tiny, "eval " + quoted(valid) + " --velocity shoulder=1e300"), valid.string() + ": ",
                   "a value is not finite here");
  EXPECT_EQ(run_fbverify(tiny, "eval " + quoted(valid) + " --velocity shoulder=1e3").exit_code, exit_code::kSuccess);
}

// Issue 19 #8: every numeric option says what it expects, and nan or inf is no number.
TEST(CliErrors, NumericOptionsSayWhatTheyExpect) {
  const ScratchDir dir;
  const std::string model = quoted(shipped_model("planar/model.yaml"));
  const std::pair<std::string, std::string> cases[] = {
      {"--max-boxes nan", "--max-boxes: expects a whole number >= 1 (boxes per constant), not 'nan'"},
      {"--max-boxes 0", "--max-boxes: expects a whole number >= 1"},
      {"--max-boxes 1.5", "boxes per constant"},
      {"--threads nan", "--threads: expects a whole number >= 0 (worker threads; 0: all cores), not 'nan'"},
      {"--threads 99999999999", "--threads: expects a whole number >= 0"},
      {"--threads -1", "--threads: expects"},
      {"--gap nan", "--gap: expects a number > 0 (a relative gap), not 'nan'"},
      {"--time-limit inf", "--time-limit: expects a number >= 0"},
      {"--time-limit -1", "--time-limit: expects a number >= 0"},
  };
  for (const auto& [option, says] : cases) {
    SCOPED_TRACE(option);
    const auto r = run_fbverify(dir, "constants " + model + " " + option);
    EXPECT_EQ(r.exit_code, exit_code::kBadInput) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
  const auto tune = run_fbverify(dir, "tune " + model + " --alpha nan");
  EXPECT_EQ(tune.exit_code, exit_code::kBadInput);
  EXPECT_NE(tune.err.find("--alpha: expects a number > 0 (alpha), not 'nan'"), std::string::npos) << tune.err;
}

TEST(CliErrors, PayloadOutsideItsRange) {
  const ScratchDir dir;
  const auto model = shipped_model("rover/model-payload.yaml");
  expect_bad_input(run_fbverify(dir, "eval " + quoted(model) + " --payload mass=3"), "--payload", "outside the model's payload range");
  expect_bad_input(run_fbverify(dir, "eval " + quoted(model) + " --payload candidate=99"), "--payload", "give an index");
  expect_bad_input(run_fbverify(dir, "eval " + quoted(shipped_model("rover/model.yaml")) + " --payload candidate=0"), "--payload",
                   "no `payload:` block");
}

// `eval --payload candidate=N` evaluates the model at that witness candidate: its H is the
// library's at_payload model's, and differs from the midpoint model's.
// Every output option of every command goes through one checked writer: where its file or folder
// cannot be written (here a regular file stands where a folder must be), exit 3 with the path,
// before any search or simulation, and no file is left behind.
TEST(CliErrors, AnOutputThatCannotBeWrittenIsBadInputAndLeavesNoFile) {
  const ScratchDir dir;
  const auto blocker = dir.write("blocker", "a file, not a folder\n");
  const std::string gains = test::quoted(shipped_model("planar/gains-paper-tuned.yaml"));
  const std::string budget = " --time-limit 0 --max-boxes 50 --quiet";
  const auto inside = [&](const std::string& name) { return (blocker / name).string(); };
  expect_bad_input(run_fbverify(dir, "export-mjcf " + test::quoted(shipped_model("planar/model.yaml")) + " --out " + test::quoted(inside("x.xml"))),
                   inside("x.xml"), "is a file, not a folder");
  expect_bad_input(run_fbverify(dir, "region " + gains + budget + " --out " + test::quoted(blocker)), blocker.string(),
                   "a file of that name is in the way");
  expect_bad_input(run_fbverify(dir, "tune " + test::quoted(shipped_model("planar/model.yaml")) + budget + " --figures " + test::quoted(blocker)),
                   blocker.string(), "a file of that name is in the way");
  expect_bad_input(run_fbverify(dir, "simulate " + gains + " --targets 1 --duration 0.01 --csv " + test::quoted(blocker)),
                   blocker.string(), "a file of that name is in the way");
  expect_bad_input(run_fbverify(dir, "simulate " + gains + " --targets 1 --duration 0.01 --svg " + test::quoted(inside("fig"))),
                   inside("fig-joints.svg"), "is a file, not a folder");
  expect_bad_input(run_fbverify(dir, "--certify " + gains + budget + " --report " + test::quoted(inside("r.md"))), inside("r.md"),
                   "is a file, not a folder");
  EXPECT_EQ(read_all(blocker), "a file, not a folder\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 3u) << "only the blocker and run_fbverify's stdout.txt and stderr.txt";
}

TEST(CliEval, PayloadCandidateIsTheAtPayloadModel) {
  const ScratchDir dir;
  const auto model = shipped_model("rover/model-payload.yaml");
  const RobotModel robot = load_robot_model(model);
  const auto candidates = payload_candidates(*robot.payload);
  const int last = static_cast<int>(candidates.size()) - 1;  // the heaviest payload at the box's far corner
  const auto r = run_fbverify(dir, "eval " + quoted(model) + " --state Joint_2=-1 --json --payload candidate=" + std::to_string(last));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ModelTpl<double> at = at_payload(robot, candidates[last]).rigid.cast<double>();
  VectorX<double> x = VectorX<double>::Zero(robot.nq());
  x[robot.coordinate_index("Joint_2")] = -1;
  const Eigen::MatrixXd h = mass_matrix_of<double>(at, x), midpoint = mass_matrix_of<double>(robot.rigid.cast<double>(), x);
  const auto parsed = nlohmann::json::parse(r.out).at("H");
  Eigen::MatrixXd printed(robot.nq(), robot.nq());
  for (int i = 0; i < robot.nq(); ++i)
    for (int j = 0; j < robot.nq(); ++j) printed(i, j) = parsed.at(i).at(j).get<double>();
  // eval computes in double under its rounding scope (round-upward): equal up to rounding.
  EXPECT_LE((printed - h).cwiseAbs().maxCoeff(), 1e-12 * h.cwiseAbs().maxCoeff());
  EXPECT_GT((printed - midpoint).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace fbv::test
