// fbverify tune through the binary, on the planar manipulator with a box budget (the same
// budget gives the same constants on any machine, whatever its load): the suggested gains file
// certifies, an empty alpha range and a bad --alpha have their documented exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/run_fbverify.hpp"
#include "fbv/exit_codes.hpp"

namespace fbv::test {
namespace {

// Enough boxes for an alpha range on the test model (arm joints within +-0.5 rad), fast.
const std::string kBudget = " --time-limit 0 --max-boxes 100 --quiet";

std::filesystem::path fast_planar() { return source_dir() / "tests" / "cli" / "data" / "planar-fast.yaml"; }

TEST(TuneCli, SuggestedGainsFileCertifiesWithTheSameBudget) {
  const ScratchDir dir;
  const auto gains = dir.path() / "gains.yaml";
  const test::Run tuned = run_fbverify(dir, "tune " + quoted(fast_planar()) + " --out " + quoted(gains) +
                                          " --figures " + quoted(dir.path() / "figures") + kBudget);
  ASSERT_EQ(tuned.exit_code, exit_code::kSuccess) << tuned.out << tuned.err;
  EXPECT_NE(tuned.out.find("alpha range (50) proven"), std::string::npos) << tuned.out;
  const std::string text = read_all(gains);
  // `model:` is relative to the gains file.
  EXPECT_NE(text.find("model: " + fast_planar().lexically_relative(dir.path()).generic_string()), std::string::npos)
      << text;
  const test::Run certified = run_fbverify(dir, "--certify " + quoted(gains) + kBudget);
  EXPECT_EQ(certified.exit_code, exit_code::kSuccess) << certified.out << certified.err;
  EXPECT_EQ(certified.out.rfind("CERTIFIED", 0), 0u) << certified.out;
  // The JSON gives the proven range (50), and the tuned alpha lies inside it.
  const test::Run as_json = run_fbverify(dir, "--certify " + quoted(gains) + kBudget + " --json");
  ASSERT_EQ(as_json.exit_code, exit_code::kSuccess) << as_json.out << as_json.err;
  const nlohmann::json j = nlohmann::json::parse(as_json.out);
  const auto proven = j.at("alpha_range").at("proven");
  ASSERT_TRUE(proven.is_array()) << as_json.out;
  EXPECT_LT(proven.at(0).get<double>(), j.at("alpha").get<double>());
  EXPECT_LT(j.at("alpha").get<double>(), proven.at(1).get<double>());
  for (const char* file : {"tune-kd.svg", "tune-kp.svg", "tune-kd.csv", "tune-kp.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "figures" / file)) << file;
  EXPECT_NE(read_all(dir.path() / "figures" / "tune-kp.svg").find("chosen: alpha = "), std::string::npos);
}

// --cert: the certificate of the suggested gains from the constants that tuned them, which the
// checker replays; --cert needs the --out file it certifies.
TEST(TuneCli, CertWritesTheCertificateOfTheSuggestedGainsThatCheckReplays) {
  const ScratchDir dir;
  const auto gains = dir.path() / "gains.yaml", cert = dir.path() / "gains.cert.json";
  const test::Run tuned = run_fbverify(dir, "tune " + quoted(fast_planar()) + " --out " + quoted(gains) + " --cert " + quoted(cert) + kBudget);
  ASSERT_EQ(tuned.exit_code, exit_code::kSuccess) << tuned.out << tuned.err;
  EXPECT_NE(tuned.out.find("certified: the suggested gains certify"), std::string::npos) << tuned.out;
  const test::Run checked = run_fbverify(dir, "check " + quoted(cert));
  EXPECT_EQ(checked.exit_code, exit_code::kSuccess) << checked.out << checked.err;
  const test::Run alone = run_fbverify(dir, "tune " + quoted(fast_planar()) + " --cert " + quoted(cert) + kBudget);
  EXPECT_EQ(alone.exit_code, exit_code::kBadInput) << alone.out << alone.err;
  EXPECT_NE(alone.err.find("give --out too"), std::string::npos) << alone.err;
}

// On |q_R| <= pi/2 the spring has no stiffness near the edge: K <= k for sure, no alpha exists.
TEST(TuneCli, EmptyAlphaRangeExitsNotCertifiedAndSaysWhy) {
  const ScratchDir dir;
  const test::Run r = run_fbverify(dir, "tune " + quoted(source_dir() / "models" / "planar" / "model.yaml") + " --out " +
                                      quoted(dir.path() / "gains.yaml") + kBudget);
  EXPECT_EQ(r.exit_code, exit_code::kNotCertified) << r.out << r.err;
  EXPECT_NE(r.out.find("NO ALPHA"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("K <= k"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("smaller passive domain"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "gains.yaml")) << "no gains file without an alpha range";
}

TEST(TuneCli, AlphaOutsideTheRangeIsBadInput) {
  const ScratchDir dir;
  const test::Run r = run_fbverify(dir, "tune " + quoted(fast_planar()) + " --alpha 5" + kBudget);
  EXPECT_EQ(r.exit_code, exit_code::kBadInput) << r.out << r.err;
  EXPECT_NE(r.err.find("--alpha"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not proven inside the range (50)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fbv::test
