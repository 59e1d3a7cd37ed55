// `fbverify simulate` and `fbverify export-mjcf` through the binary: a short Table II run on the
// planar model (detuning K_D overshoots more), the CSV files, and the exported MJCF loading in
// MuJoCo.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_fbverify.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/simulate/mujoco_model.hpp"

namespace fbv::test {
namespace {

const std::string kPlanarGains = quoted(shipped_model("planar/gains-paper.yaml"));

nlohmann::json simulate_json(const ScratchDir& dir, const std::string& options) {
  const test::Run r = run_fbverify(dir, "simulate " + kPlanarGains + " --targets 2 --duration 3 --json " + options);
  EXPECT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(SimulateCli, ShortPlanarRunWritesCsvAndFiguresAndDetuningOvershootsMore) {
  const ScratchDir dir;
  const nlohmann::json tuned =
      simulate_json(dir, "--csv " + quoted(dir.path() / "csv") + " --svg " + quoted(dir.path() / "fig"));
  const nlohmann::json detuned = simulate_json(dir, "--detune 0.074");
  const auto& s = tuned["summary"];
  EXPECT_EQ(s["responses"], 4);
  EXPECT_EQ(s["diverged"], 0);
  EXPECT_EQ(s["left_domain"], 0);
  EXPECT_GT(s["rms_error"].get<double>(), 0.0);
  EXPECT_EQ(tuned["moves"].size(), 2u);
  EXPECT_EQ(tuned["moves"][0]["joints"].size(), 2u);
  EXPECT_GT(detuned["summary"]["overshoot_percent"].get<double>(), s["overshoot_percent"].get<double>());
  EXPECT_EQ(detuned["kd_factor"], 0.074);
  // One CSV per move: a header and one row per 10 ms over 3 s; two figures.
  const std::string csv = read_all(dir.path() / "csv" / "move-01.csv");
  EXPECT_EQ(csv.rfind("t,y_r,q_R,q_A,q_B,y_r_error,q_R_error,q_A_error,q_B_error,a_hat_q_A,a_hat_q_B\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 302);
  for (const char* figure : {"fig-joints.svg", "fig-base.svg"}) {
    const std::string svg = read_all(dir.path() / figure);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u) << figure;
    EXPECT_NE(svg.find(std::string(figure) == "fig-joints.svg" ? ">q_A<" : ">q_R<"), std::string::npos) << figure;
  }
}

TEST(SimulateCli, TableOnStdoutAndGainsWithoutAlphaAreBadInput) {
  const ScratchDir dir;
  const test::Run r = run_fbverify(dir, "simulate " + kPlanarGains + " --targets 2 --duration 2 --verbose");
  EXPECT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  for (const char* expected : {"move 1", "move 2", "average", "peak |q_R|", "settling (s)"})
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << " in\n" << r.out;
  const auto gains = dir.write("gains.yaml", "model: " + std::filesystem::absolute(shipped_model("planar/model.yaml")).string() +
                                                 "\nK_P: 161.3\nK_I: 45\nK_D: 47.3\n");
  const test::Run no_alpha = run_fbverify(dir, "simulate " + quoted(gains));
  EXPECT_EQ(no_alpha.exit_code, exit_code::kBadInput);
  EXPECT_NE(no_alpha.err.find("no alpha"), std::string::npos) << no_alpha.err;
}

// The convergence check of docs/simulation.md on a short run: halving the 0.2 ms step changes
// the metrics by < 1%.
TEST(SimulateCli, HalvingTheStepChangesTheMetricsByLessThanOnePercent) {
  const ScratchDir dir;
  const test::Run r =
      run_fbverify(dir, "simulate " + kPlanarGains + " --targets 1 --duration 2 --check-step --json");
  EXPECT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["step_check_passed"], true);
  ASSERT_GE(j["step_check"].size(), 4u);
  for (const auto& m : j["step_check"]) EXPECT_LT(m["relative_change"].get<double>(), 0.01) << m.dump();
}

// --planner mpc: the JSON records the planner and the base's settling; its options are checked
// together and need the planner.
TEST(SimulateCli, PlannerRunRecordsItsOptionsAndRejectsInconsistentOnes) {
  const ScratchDir dir;
  const nlohmann::json planned = simulate_json(dir, "--planner mpc --mpc-horizon 0.3 --mpc-arm-start measured");
  EXPECT_EQ(planned["planner"]["kind"], "mpc");
  EXPECT_EQ(planned["planner"]["horizon"], 0.3);
  EXPECT_EQ(planned["planner"]["arm_start"], "measured");
  EXPECT_EQ(planned["summary"]["responses"], 4);
  EXPECT_TRUE(planned["summary"].contains("base_settling_time"));
  EXPECT_TRUE(planned["moves"][0].contains("base_settling_time"));
  EXPECT_EQ(simulate_json(dir, "")["planner"], "none");
  expect_bad_input(run_fbverify(dir, "simulate " + kPlanarGains + " --mpc-horizon 0.3"), "--mpc-horizon",
                   "needs --planner mpc");
  expect_bad_input(run_fbverify(dir, "simulate " + kPlanarGains + " --planner mpc --mpc-replan-period 0.5"),
                   "--mpc-replan-period", "longer than the horizon");
}

// --from-region on a region that is not guaranteed: nothing sampled, exit 2, unless --level
// asks for a sublevel set, which is then labelled as not proven; a short run finds no
// counterexample and reports both slices and the worst case with its initial state.
TEST(SimulateCli, FromRegionSaysNotGuaranteedAndSamplesAnExplicitLevel) {
  const ScratchDir dir;
  const std::string command = "simulate " + quoted(shipped_model("planar/gains-paper-tuned.yaml")) +
                              " --from-region 4 --region-json " +
                              quoted(source_dir() / "tests/simulate/data/planar-pitch-1.4-region.json");
  const test::Run refused = run_fbverify(dir, command);
  EXPECT_EQ(refused.exit_code, exit_code::kInconclusive) << refused.err;
  EXPECT_NE(refused.out.find("NOT GUARANTEED"), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("nothing sampled"), std::string::npos) << refused.out;
  const test::Run r = run_fbverify(dir, command + " --level 0.01 --json");
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["checked"], true);
  EXPECT_EQ(j["region"]["proven"], false);
  EXPECT_EQ(j["region"]["sampled_level"], 0.01);
  EXPECT_EQ(j["samples"], 4);
  ASSERT_EQ(j["slices"].size(), 2u);
  for (const auto& s : j["slices"]) {
    EXPECT_EQ(s["samples"], 2) << s.dump();
    EXPECT_EQ(s["converged"], 2) << s.dump();
    EXPECT_LT(s["max_relative_increase"].get<double>(), 0.0) << s.dump();
  }
  EXPECT_EQ(j["counterexamples"].size(), 0u);
  EXPECT_EQ(j["worst"]["x"].size(), 4u);  // the initial state, every coordinate
  EXPECT_EQ(j["target"]["q_A"], 0.0);
  const test::Run text = run_fbverify(dir, replaced(command, "--from-region 4", "--from-region 2") + " --level 0.01 --seed 2");
  EXPECT_EQ(text.exit_code, exit_code::kSuccess) << text.err;
  for (const char* expected : {"NOT a proven region", "active-rest", "passive-rest", "worst case", "no counterexample"})
    EXPECT_NE(text.out.find(expected), std::string::npos) << expected << " in\n" << text.out;
  const auto not_a_region = dir.write("region.json", "{\"model\": \"m.yaml\"}\n");
  expect_bad_input(run_fbverify(dir, "simulate " + quoted(shipped_model("planar/gains-paper-tuned.yaml")) +
                                         " --from-region 2 --region-json " + quoted(not_a_region)),
                   not_a_region.string(), "not a region.json of `fbverify region`");
}

TEST(ExportMjcfCli, WritesTheModelMujocoLoads) {
  const ScratchDir dir;
  const auto file = dir.path() / "rover.xml";
  const test::Run r = run_fbverify(dir, "export-mjcf " + quoted(shipped_model("rover/model.yaml")) + " --out " + quoted(file));
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  const RobotModel robot = load_robot_model(shipped_model("rover/model.yaml"));
  const MujocoModel mujoco(robot, read_all(file));
  EXPECT_EQ(mujoco.nq(), 6);
  const test::Run to_stdout = run_fbverify(dir, "export-mjcf " + quoted(shipped_model("rover/model.yaml")));
  EXPECT_EQ(to_stdout.out, read_all(file));
}

}  // namespace
}  // namespace fbv::test
