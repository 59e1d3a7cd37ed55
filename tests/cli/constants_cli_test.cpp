// `fbverify constants --compare`: estimates classified in the JSON, the constants they name
// computed even outside --only, and a bad estimates file refused before any search.
#include <nlohmann/json.hpp>

#include <fstream>

#include "cli/run_fbverify.hpp"

namespace fbv::test {
namespace {

std::filesystem::path write_estimates(const ScratchDir& dir, const std::string& text) {
  const auto path = dir.path() / "estimates.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(ConstantsCli, CompareClassifiesEstimatesAndComputesWhatTheyName) {
  const ScratchDir dir;
  const auto r = run_fbverify(dir, "constants --json --only lambda_max_H --compare " +
                                       quoted(write_estimates(dir, "k_g: 0\nmax_norm_g: 1e9\n")) + " " +
                                       quoted(write_tiny_model(dir)));
  ASSERT_EQ(r.exit_code, exit_code::kSuccess) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["constants"].contains("k_g"));
  EXPECT_TRUE(j["constants"].contains("max_norm_g"));
  EXPECT_EQ(j["estimates"]["k_g"]["verdict"], "under_estimate");
  EXPECT_EQ(j["estimates"]["k_g"]["estimate"], "0");
  EXPECT_EQ(j["estimates"]["max_norm_g"]["verdict"], "valid_bound");
  EXPECT_EQ(j["estimates"]["max_norm_g"]["upper"], j["constants"]["max_norm_g"]["upper"]);
}

TEST(ConstantsCli, CompareRefusesAnUnknownNameWithItsLine) {
  const ScratchDir dir;
  const auto estimates = write_estimates(dir, "k_g: 1\nkg: 2\n");
  expect_bad_input(run_fbverify(dir, "constants --compare " + quoted(estimates) + " " + quoted(write_tiny_model(dir))),
                   estimates.string() + ":2:1", "'kg' is not a constant fbverify computes");
}

}  // namespace
}  // namespace fbv::test
