#include "fbv/shard/shard_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "fbv/io/input_error.hpp"
#include "model/test_models.hpp"

namespace fbv::shard {
namespace {

ShardPart sample_part(const test::ScratchDir& dir) {
  ShardPart part;
  ShardJob& job = part.job;
  job.tool_version = "0.2.0";
  job.model = dir.write("model.yaml", "m");
  job.gains = dir.write("gains.yaml", "g");
  job.input_sha256 = {{job.model, "aa"}, {job.gains, "bb"}};
  job.shards = 3;
  job.shard = 1;
  job.pieces = 6;
  job.max_boxes = 600;
  job.max_boxes_per_piece = 100;
  job.relative_gap = 1e-3;
  job.constants.push_back({ConstantId::kKg, {0.1, -1.0 / 3}, 80.25, {1, 4}});
  bnb::Result r;
  r.lower = 1.0 / 3;
  r.upper = INFINITY;
  r.witness = {0.5, -0.25};
  r.witness_parameters = {{"payload.candidate", 2}};
  r.status = bnb::Status::kBudgetExhausted;
  r.boxes = 7;
  r.seconds = 0.125;
  r.cover.splits = {1, -1, 0, -1, -1};
  r.cover.leaf_bound = {1.5, -INFINITY, 0x1.8p-3};
  part.results.push_back({ConstantId::kKg, 4, r});
  return part;
}

TEST(ShardFile, APartRoundTripsExactly) {
  test::ScratchDir dir;
  const ShardPart part = sample_part(dir);
  const auto file = dir.path() / "sub" / "part.json";
  std::filesystem::create_directory(dir.path() / "sub");
  ShardFile::write(part, file);
  const ShardPart back = ShardFile::read_part(file);
  EXPECT_EQ(back.job.model, part.job.model);  // written relative to sub/, read back absolute
  EXPECT_EQ(back.job.input_sha256, part.job.input_sha256);
  EXPECT_EQ(back.job.shard, 1u);
  EXPECT_EQ(back.job.constants[0].incumbent_witness, part.job.constants[0].incumbent_witness);
  EXPECT_EQ(back.job.constants[0].pieces, (std::vector<std::size_t>{1, 4}));
  ASSERT_EQ(back.results.size(), 1u);
  const bnb::Result& r = back.results[0].result;
  EXPECT_EQ(r.lower, 1.0 / 3);
  EXPECT_EQ(r.upper, INFINITY);
  EXPECT_EQ(r.witness_parameters, part.results[0].result.witness_parameters);
  EXPECT_EQ(r.status, bnb::Status::kBudgetExhausted);
  EXPECT_EQ(r.cover.splits, part.results[0].result.cover.splits);
  EXPECT_EQ(r.cover.leaf_bound, part.results[0].result.cover.leaf_bound);
  EXPECT_THROW(ShardFile::read_job(file), InputError);  // a part is not a job
}

TEST(ShardFile, ReadingIsStrict) {
  test::ScratchDir dir;
  ShardJob job = sample_part(dir).job;
  const auto file = dir.path() / "job.json";
  ShardFile::write(job, file);
  const std::string text = test::read_all(file);
  const auto refused = [&](std::string edited, const std::string& says) {
    const auto bad = dir.write("bad.json", edited);
    try {
      ShardFile::read_job(bad);
      ADD_FAILURE() << "accepted: " << edited;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
  };
  std::string t = text;
  refused(t.replace(t.find("\"shards\""), 8, "\"shards\": 2, \"shards\""), "appears twice");
  t = text;
  refused(t.replace(t.find("\"0x1.0624dd2f1a9fcp-10\""), 23, "0.001"), "field `budget.relative_gap`");
  t = text;
  refused(t.replace(t.find("\"shard\": 1"), 10, "\"shard\": 3"), "shard < shards");
  EXPECT_NO_THROW(ShardFile::read_job(file));
}

}  // namespace
}  // namespace fbv::shard
