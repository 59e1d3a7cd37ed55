// plan-shards, run-shard and merge end to end on the planar arm's tuned gains: the merged
// certificate gives the verdict of one --certify with the same box budget and replays with the
// unchanged `fbverify check`; parts that do not make up one plan are refused naming what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/run_fbverify.hpp"

namespace fbv::test {
namespace {

namespace fs = std::filesystem;

// --time-limit 0: a box budget alone, so both runs are deterministic.
constexpr const char* kBudget = " --max-boxes 5000 --quiet";

class ShardCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir();
    fs::copy(shipped_model("planar"), dir_->path() / "planar");
    const test::Run single = run_fbverify(*dir_, "--certify " + quoted(gains()) + " --time-limit 0" + kBudget + " --cert " +
                                               quoted(dir_->path() / "single.cert.json"));
    single_exit_ = single.exit_code;
    ASSERT_TRUE(single_exit_ == exit_code::kSuccess || single_exit_ == exit_code::kInconclusive) << single.out << single.err;
    const test::Run plan = run_fbverify(*dir_, "plan-shards " + quoted(gains()) + " --shards 2 --pieces 4 --max-boxes 5000" +
                                             " --out " + quoted(dir_->path() / "jobs"));
    ASSERT_EQ(plan.exit_code, exit_code::kSuccess) << plan.out << plan.err;
    fs::create_directory(dir_->path() / "parts");
    for (int i = 0; i < 2; ++i) {
      const test::Run run = run_fbverify(*dir_, "run-shard " + quoted(job(i)) + " --out " + quoted(part(i)));
      ASSERT_EQ(run.exit_code, exit_code::kSuccess) << run.out << run.err;
    }
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path gains() { return dir_->path() / "planar/gains-paper-tuned.yaml"; }
  static fs::path job(int i) { return dir_->path() / "jobs" / ("shard-" + std::to_string(i) + ".json"); }
  static fs::path part(int i) { return dir_->path() / "parts" / ("part-" + std::to_string(i) + ".json"); }
  static inline ScratchDir* dir_ = nullptr;
  static inline int single_exit_ = -1;
};

TEST_F(ShardCli, TheMergeGivesTheSingleRunsVerdictAndACertificateCheckReplays) {
  const fs::path cert = dir_->path() / "merged.cert.json";
  const test::Run merged = run_fbverify(*dir_, "merge " + quoted(part(0)) + " " + quoted(part(1)) + " --cert " + quoted(cert) +
                                             " --json-out " + quoted(dir_->path() / "merged.json"));
  EXPECT_EQ(merged.exit_code, single_exit_) << merged.out << merged.err;
  EXPECT_EQ(merged.exit_code, exit_code::kSuccess) << merged.out << merged.err;
  EXPECT_NE(merged.out.find("CERTIFIED"), std::string::npos) << merged.out;
  const test::Run check = run_fbverify(*dir_, "check " + quoted(cert));
  EXPECT_EQ(check.exit_code, exit_code::kSuccess) << check.out << check.err;
  // The same job gives the same part: determinism is what lets a lost worker simply run again.
  const fs::path again = dir_->path() / "parts/again.json";
  ASSERT_EQ(run_fbverify(*dir_, "run-shard " + quoted(job(1)) + " --out " + quoted(again) + " --threads 1").exit_code,
            exit_code::kSuccess);
  const auto without_seconds = [](std::string text) {
    std::string out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.find("\"seconds\"") == std::string::npos) out += line + "\n";
    return out;
  };
  EXPECT_EQ(without_seconds(read_all(again)), without_seconds(read_all(part(1))));
}

// merge takes the workers' leaf bounds as they are (re-evaluating them is check's replay): a part
// with a forged one merges, and its certificate is rejected by check.
TEST_F(ShardCli, AForgedLeafBoundMergesButItsCertificateIsRejected) {
  std::string text = read_all(part(1));
  const auto bounds = text.find("\"leaf_bounds\"");
  ASSERT_NE(bounds, std::string::npos);
  const auto first = text.find('"', text.find('[', bounds)), end = text.find('"', first + 1);
  text.replace(first, end - first + 1, "\"0x1p-20\"");
  const fs::path forged = dir_->path() / "parts/forged.json", cert = dir_->path() / "forged.cert.json";
  std::ofstream(forged) << text;
  const test::Run merged = run_fbverify(*dir_, "merge " + quoted(part(0)) + " " + quoted(forged) + " --cert " + quoted(cert));
  ASSERT_NE(merged.exit_code, exit_code::kBadInput) << merged.err;
  const test::Run check = run_fbverify(*dir_, "check " + quoted(cert));
  EXPECT_EQ(check.exit_code, exit_code::kCertificateRejected) << check.out;
  EXPECT_NE(check.out.find("recorded leaf bounds differ from the re-evaluated ones"), std::string::npos) << check.out;
}

TEST_F(ShardCli, AMissingPartIsRefusedNamingItsPiecesAndShard) {
  expect_bad_input(run_fbverify(*dir_, "merge " + quoted(part(0))), "merge: lambda_max_H",
                   "pieces 1, 3 missing (shard 1's part)");
}

TEST_F(ShardCli, ADuplicatedPartIsRefusedNamingThePiece) {
  expect_bad_input(run_fbverify(*dir_, "merge " + quoted(part(0)) + " " + quoted(part(1)) + " " + quoted(part(0))),
                   "merge: lambda_max_H", "piece 0 is in 2 parts");
}

TEST_F(ShardCli, APartWhoseInputsChangedIsRefusedNamingTheFile) {
  ScratchDir other;
  fs::copy(shipped_model("planar"), other.path() / "planar");
  const fs::path changed = other.path() / "planar/gains-paper-tuned.yaml";
  ASSERT_EQ(run_fbverify(other, "plan-shards " + quoted(changed) + " --shards 1 --max-boxes 64 --out " +
                                    quoted(other.path() / "jobs")).exit_code,
            exit_code::kSuccess);
  const fs::path job0 = other.path() / "jobs/shard-0.json", part0 = other.path() / "part-0.json";
  ASSERT_EQ(run_fbverify(other, "run-shard " + quoted(job0) + " --out " + quoted(part0)).exit_code, exit_code::kSuccess);
  std::ofstream(changed, std::ios::app) << "# edited after planning\n";
  expect_bad_input(run_fbverify(other, "run-shard " + quoted(job0) + " --out " + quoted(other.path() / "x.json")),
                   changed.string(), "SHA-256 is not the one");
  expect_bad_input(run_fbverify(other, "merge " + quoted(part0)), changed.string(), "SHA-256 is not the one");
  // Parts of two plans: the hashes differ, whatever else is equal.
  expect_bad_input(run_fbverify(*dir_, "merge " + quoted(part(0)) + " " + quoted(part0)), part0.string(), "not of the same plan");
}

TEST_F(ShardCli, AJobIsReadStrictly) {
  std::string text = read_all(job(0));
  text.replace(text.find("\"kind\""), 6, "\"kind\": \"job\", \"extra\"");
  const fs::path edited = dir_->path() / "edited.json";
  std::ofstream(edited) << text;
  expect_bad_input(run_fbverify(*dir_, "run-shard " + quoted(edited) + " --out " + quoted(dir_->path() / "x.json")),
                   edited.string(), "unknown field `extra`");
  expect_bad_input(run_fbverify(*dir_, "merge " + quoted(job(0))), job(0).string(), "expected a part");
  expect_bad_input(run_fbverify(*dir_, "plan-shards " + quoted(gains()) + " --shards 3 --pieces 2 --out " +
                                           quoted(dir_->path() / "j")),
                   "--pieces", "at least one piece per shard");
}

}  // namespace
}  // namespace fbv::test
