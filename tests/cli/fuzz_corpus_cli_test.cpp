// Every input of the fuzz corpora (the seeds copied from models/, tests/fuzz/seeds/ with the
// fuzzer's findings kept there) through the binary: `info`, `eval` and `--certify` end in an
// answer (0, 1, 2) or in bad input (3), `check` also in a rejected certificate (5), never in an
// internal error (4) or a signal.
#include <algorithm>

#include "cli/run_fbverify.hpp"
#include "fbv/model/urdf_reader.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace fbv::test {
namespace {

std::vector<std::filesystem::path> corpus(const std::string& harness) {
  std::vector<std::filesystem::path> files;
  for (const auto& dir : {std::filesystem::path(FBV_FUZZ_SEED_DIR) / harness, source_dir() / "tests/fuzz/seeds" / harness})
    for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// --time-limit 0: the box budget alone ends each search, the same on every machine.
constexpr const char* kBudget = " --max-boxes 50 --time-limit 0 --threads 1 --quiet";

void expect_answer(const ScratchDir& dir, const std::string& arguments) {
  const Run r = run_fbverify(dir, arguments);
  EXPECT_TRUE((r.exit_code >= exit_code::kSuccess && r.exit_code <= exit_code::kBadInput) ||
              r.exit_code == exit_code::kCertificateRejected)
      << "fbverify " << arguments << ": exit " << r.exit_code << ": " << r.err;
}

// The three commands on a model file in `dir` (the certified gains are K = k I, any size).
void expect_answers_on_model(const ScratchDir& dir, const std::filesystem::path& model) {
  const auto gains = dir.write("gains.yaml", "K_P: 100\nK_I: 10\nK_D: 20\n");
  expect_answer(dir, "info " + quoted(model));
  expect_answer(dir, "eval " + quoted(model));
  expect_answer(dir, "--certify " + quoted(gains) + " --model " + quoted(model) + kBudget);
}

TEST(FuzzCorpusCli, ModelFiles) {
  const auto inputs = corpus("model");
  ASSERT_GE(inputs.size(), 9u);
  for (const auto& input : inputs) {
    SCOPED_TRACE(input.string());
    const ScratchDir dir;
    fuzz::copy_model_files(dir.path());
    expect_answers_on_model(dir, dir.write("model.yaml", read_all(input)));
  }
}

// Under the model the URDF harness loads it with, or, for a URDF read_urdf refuses, a model
// that only names it.
TEST(FuzzCorpusCli, UrdfFiles) {
  const auto inputs = corpus("urdf");
  ASSERT_GE(inputs.size(), 3u);
  for (const auto& input : inputs) {
    SCOPED_TRACE(input.string());
    const ScratchDir dir;
    const auto urdf = dir.write("robot.urdf", read_all(input));
    std::optional<std::string> model;
    try {
      model = fuzz::model_for_urdf(read_urdf(urdf), "robot.urdf");
    } catch (const InputError&) {
    }
    expect_answers_on_model(dir, dir.write("model.yaml", model.value_or("urdf: robot.urdf\nactive: [j]\ngravity: [0, 0, -9.81]\n")));
  }
}

TEST(FuzzCorpusCli, GainsFiles) {
  const auto inputs = corpus("gains");
  ASSERT_GE(inputs.size(), 10u);
  for (const auto& input : inputs) {
    SCOPED_TRACE(input.string());
    const ScratchDir dir;
    const auto gains = dir.write("gains.yaml", read_all(input));
    for (const char* model : {"planar/model.yaml", "rover/model-small-passive.yaml"})
      expect_answer(dir, "--certify " + quoted(gains) + " --model " + quoted(shipped_model(model)) + kBudget);
  }
}

// Alone, and in a copy of the tree the shipped certificates name their inputs in (proofs/ beside
// models/), where a shipped one replays.
TEST(FuzzCorpusCli, CertificateFiles) {
  const auto inputs = corpus("certificate");
  ASSERT_GE(inputs.size(), 3u);
  const ScratchDir tree;
  std::filesystem::copy(source_dir() / "models", tree.path() / "models", std::filesystem::copy_options::recursive);
  std::filesystem::create_directory(tree.path() / "proofs");
  for (const auto& input : inputs) {
    SCOPED_TRACE(input.string());
    const ScratchDir dir;
    expect_answer(dir, "check " + quoted(dir.write("c.json", read_all(input))));
    const auto beside = tree.path() / "proofs" / "c.json";
    std::filesystem::copy_file(input, beside, std::filesystem::copy_options::overwrite_existing);
    expect_answer(tree, "check " + quoted(beside));
  }
}

}  // namespace
}  // namespace fbv::test
