// The result JSON's owner: what ResultFile::to_json writes of a real certification (the tiny
// model, searched on a small box budget) reads back with the same verdict, conditions, constants
// and hashes; the file round-trips through write and read; a newer format_version is refused,
// the current one and none (results older than the key) are read.
#include <gtest/gtest.h>

#include "fbv/conditions/certificate.hpp"
#include "fbv/certify/sweep.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/model/robot_model.hpp"
#include "fbv/report/result_file.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

using report::ResultFile;

struct Certified {
  RobotModel robot;
  Gains gains;
  GainsVerdict verdict;
};

Certified certify_tiny(const ScratchDir& dir) {
  const auto model = write_tiny_model(dir);
  const auto gains_file = dir.write("gains.yaml", "K_P: 100\nK_I: 10\nK_D: 20\nalpha: 0.5\n");
  Certified c{load_robot_model(model), {}, {}};
  c.gains = load_gains(gains_file, c.robot);
  c.verdict = certify_gains(c.robot, c.gains, {.time_limit_seconds = 0, .max_boxes = 200});
  return c;
}

TEST(ResultFile, WhatItWritesReadsBack) {
  const ScratchDir dir;
  const Certified c = certify_tiny(dir);
  const nlohmann::json j = ResultFile::to_json(c.verdict, c.gains, c.robot, {1e-3, 0, 200});
  EXPECT_EQ(j.at("format_version"), ResultFile::kFormatVersion);
  ResultFile::write(j, dir.path() / "result.json");
  const report::Result r = ResultFile::read(dir.path() / "result.json");

  EXPECT_EQ(r.verdict, c.verdict.verdict);
  EXPECT_EQ(r.alpha, c.verdict.alpha);
  EXPECT_EQ(r.model_file, c.robot.model_file.string());
  EXPECT_EQ(r.gains_file, c.gains.file.string());
  EXPECT_EQ(r.relative_gap, 1e-3);
  ASSERT_EQ(r.conditions.size(), c.verdict.conditions.size());
  for (std::size_t i = 0; i < r.conditions.size(); ++i) {
    const ConditionResult& written = c.verdict.conditions[i];
    const report::ConditionRow& read = r.conditions[i];
    EXPECT_EQ(read.id, to_string(written.id));
    EXPECT_EQ(read.truth, written.truth) << read.id;
    EXPECT_EQ(read.decides, written.decides) << read.id;
    EXPECT_EQ(read.margin.lower, written.margin.lower()) << read.id;
    EXPECT_EQ(read.margin.upper, written.margin.upper()) << read.id;
    EXPECT_EQ(read.uses, names_of(written.uses)) << read.id;
  }
  ASSERT_EQ(r.constants.size(), c.verdict.report.constants.size());
  for (const auto& row : r.constants) {
    const CertifiedConstant& k = c.verdict.report.get(*constant_id_of(row.name));
    EXPECT_EQ(row.enclosure.lower, k.lower) << row.name;
    EXPECT_EQ(row.enclosure.upper, k.upper) << row.name;
  }
  // Every input the loaders read is hashed: model file, URDF, gains file.
  EXPECT_EQ(r.sha256.size(), c.robot.input_files.size() + 1);
  for (const auto& [file, hash] : r.sha256) EXPECT_EQ(hash, sha256_of_file(file)) << file;
}

TEST(ResultFile, RefusesANewerFormatVersion) {
  const ScratchDir dir;
  const Certified c = certify_tiny(dir);
  nlohmann::json j = ResultFile::to_json(c.verdict, c.gains, c.robot, {1e-3, 0, 200});
  EXPECT_NO_THROW(ResultFile::from_json(j, "now.json"));
  j["format_version"] = ResultFile::kFormatVersion + 1;
  try {
    ResultFile::from_json(j, "later.json");
    FAIL() << "a result of a newer format was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("later.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
  j.erase("format_version");  // written before the key existed
  EXPECT_EQ(ResultFile::from_json(j, "older.json").verdict, c.verdict.verdict);
}

TEST(ResultFile, AnUnwritableFileIsAnInputErrorNamingIt) {
  const ScratchDir dir;
  const Certified c = certify_tiny(dir);
  const auto target = dir.path() / "no-such-folder" / "result.json";
  try {
    ResultFile::write(ResultFile::to_json(c.verdict, c.gains, c.robot, {}), target);
    FAIL() << "wrote into a missing folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(target));
}

}  // namespace
}  // namespace fbv::test
