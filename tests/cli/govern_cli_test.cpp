// `fbverify govern` through the binary, the short governed case CI runs: a planar move on the
// region docs/ ships, written as JSON; the cross-check of two targets; bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_fbverify.hpp"
#include "fbv/exit_codes.hpp"

namespace fbv::test {
namespace {

const std::string kPlanar = quoted(shipped_model("planar/gains-paper-tuned.yaml")) + " --model " +
                            quoted(shipped_model("planar/model-pitch-1.4.yaml")) + " --region " +
                            quoted(source_dir() / "docs/figures/planar-certified/region.json");

TEST(GovernCli, APlanarMoveIsScheduledAndWrittenAsAJointTrajectory) {
  const ScratchDir dir;
  const auto out = dir.path() / "traj.json";
  const test::Run r = run_fbverify(dir, "govern " + kPlanar + " --to q_B=-0.5,q_A=0.7 --out " + quoted(out) +
                                            " --figures " + quoted(dir.path() / "fig"));
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.out << r.err;
  EXPECT_NE(r.out.find("every switch proven inside the region"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(read_all(out));
  EXPECT_EQ(j.at("joint_names"), nlohmann::json::array({"q_A", "q_B"}));
  EXPECT_GT(j.at("points").size(), 2u);
  EXPECT_EQ(j.at("points").back().at("positions"), nlohmann::json::array({0.7, -0.5}));
  const double level = j.at("fbverify").at("level");
  for (const auto& p : j.at("fbverify").at("points")) EXPECT_LT(p.at("W_upper_bound").get<double>(), level);
  for (const char* f : {"W.svg", "W.csv", "schedule.svg", "schedule.csv"})
    EXPECT_FALSE(read_all(dir.path() / "fig" / f).empty()) << f;
}

TEST(GovernCli, TheCrossCheckFindsNoGovernedMoveOutside) {
  const ScratchDir dir;
  const test::Run r = run_fbverify(dir, "govern " + kPlanar + " --cross-check 2 --json");
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("outcomes").size(), 2u);
  EXPECT_EQ(j.at("governed_outside"), 0);
  EXPECT_EQ(j.at("steps_admitted_outside"), 0);
}

TEST(GovernCli, BadTargetsAndOutputsAreBadInput) {
  const ScratchDir dir;
  expect_bad_input(run_fbverify(dir, "govern " + kPlanar + " --to 0.1"), "--to", "1 values for 2 active joints");
  expect_bad_input(run_fbverify(dir, "govern " + kPlanar + " --to q_A=x,q_B=0"), "--to", "not a finite number");
  expect_bad_input(run_fbverify(dir, "govern " + kPlanar + " --to q_C=0,q_B=0"), "--to", "no active joint is named");
  expect_bad_input(run_fbverify(dir, "govern " + kPlanar + " --to 0,0 --out " + quoted(dir.path() / "t.txt")), "t.txt",
                   ".json");
  expect_bad_input(run_fbverify(dir, "govern " + kPlanar), "govern", "--to");
}

}  // namespace
}  // namespace fbv::test
