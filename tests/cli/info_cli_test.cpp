// `fbverify info`: what fbverify understood of a model file, here the base and the mount that a
// model file declares instead of a wrapper URDF (docs/model-format.md, "Mounting an arm").
#include <nlohmann/json.hpp>

#include "cli/run_fbverify.hpp"

namespace fbv::test {
namespace {

constexpr std::string_view kBaseAndMount =
    "base: {mass: 60.5, com: [0.03, -0.02, 0.1], inertia: {ixx: 2.1, iyy: 3.4, izz: 4.0, ixy: 0.1}}\n"
    "mount: {xyz: [0.25, -0.04, 0.2], rpy: [0, 0, 1.2]}\n";

bool encloses(const nlohmann::json& interval, double x) {
  return interval.at(0).get<double>() <= x && x <= interval.at(1).get<double>();
}

TEST(InfoCli, ShowsTheMergedBaseAndTheMount) {
  const ScratchDir dir;
  const auto r = run_fbverify(dir, "info " + quoted(write_tiny_model(dir, std::string(kTinyModel) + std::string(kBaseAndMount))));
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  EXPECT_EQ(r.err, "");
  // Read back from the merged body: the COM and the inertia about it are those declared.
  EXPECT_NE(r.out.find("(base)           60.5 (model file `base:`"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("COM [0.03, -0.02, 0.1] m, inertia about the COM ixx 2.1 iyy 3.4 izz 4 ixy 0.1 ixz 0 iyz 0"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total            64"), std::string::npos) << r.out;  // 3.5 kg of arm and 60.5 of base
  EXPECT_NE(r.out.find("mount: the URDF root link at xyz [0.25, -0.04, 0.2] m, rpy [0, 0, 1.2] rad"), std::string::npos)
      << r.out;
}

// What scripts read instead of scraping the text: every number as the enclosure the model holds.
TEST(InfoCli, JsonGivesTheEnclosures) {
  const ScratchDir dir;
  const auto r = run_fbverify(dir, "info --json " + quoted(write_tiny_model(dir, std::string(kTinyModel) + std::string(kBaseAndMount))));
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["name"], "tiny");
  ASSERT_EQ(j["coordinates"].size(), 3u);
  EXPECT_EQ(j["coordinates"][0]["name"], "z");
  EXPECT_EQ(j["coordinates"][2]["role"], "active");
  EXPECT_TRUE(encloses(j["coordinates"][1]["domain"], 0.5));
  EXPECT_EQ(j["locked"][0]["name"], "wrist");
  EXPECT_TRUE(encloses(j["total_mass"], 64.0));
  EXPECT_TRUE(encloses(j["link_masses"]["arm"], 1.0));
  EXPECT_TRUE(encloses(j["base"]["mass"], 60.5));
  EXPECT_TRUE(encloses(j["base"]["com"][2], 0.1));
  EXPECT_TRUE(encloses(j["base"]["inertia"]["ixy"], 0.1));
  EXPECT_TRUE(encloses(j["base"]["inertia"]["iyz"], 0.0));
  EXPECT_TRUE(encloses(j["mount"]["rpy"][2], 1.2));
  EXPECT_TRUE(j["payload"].is_null());
  EXPECT_EQ(j["preload"][0]["coordinate"], "z");
  EXPECT_TRUE(encloses(j["preload"][0]["cancelled_weight"], 64.0 * 9.81));
  EXPECT_EQ(j["suspension"]["n"], 2);
  EXPECT_TRUE(j["warnings"].empty());
  // A warning is in the JSON too (and on stderr, as for every command).
  const std::string stiff = replaced(std::string(kTinyModel), "[\"2*k\", \"0\"]", "[\"-2*k\", \"0\"]");
  const auto w = run_fbverify(dir, "info --json " + quoted(write_tiny_model(dir, stiff)));
  ASSERT_EQ(w.exit_code, exit_code::kSuccess) << w.err;
  const auto warnings = nlohmann::json::parse(w.out)["warnings"];
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].get<std::string>().find("K_s is not positive definite"), std::string::npos);
}

}  // namespace
}  // namespace fbv::test
