// region.json's owner: every shipped region.json (the figures' and the simulate tests') reads
// back into a RegionResult that writes out the same JSON, key for key and bit for bit; a newer
// format_version and a file missing a key are bad input naming the file.
#include "fbv/region/region_file.hpp"

#include <gtest/gtest.h>

#include "fbv/io/input_error.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

const char* const kShipped[] = {"docs/figures/planar-certified/region.json", "docs/figures/planar-paper/region.json",
                                "docs/figures/rover-certified/region.json", "docs/figures/rover-paper/region.json",
                                "tests/simulate/data/planar-pitch-1.4-region.json"};

nlohmann::json parsed(const std::filesystem::path& file) { return nlohmann::json::parse(read_all(file)); }

// What the file holds comes out unchanged; only the keys added since it was written are new.
TEST(RegionFile, EveryShippedRegionReadsBackToTheSameJson) {
  for (const char* relative : kShipped) {
    const std::filesystem::path file = source_dir() / relative;
    const nlohmann::json written = parsed(file);
    const nlohmann::json again = RegionFile::to_json(RegionFile::read(file));
    for (const auto& change : nlohmann::json::diff(written, again)) {
      const std::string path = change.at("path");
      EXPECT_EQ(change.at("op"), "add") << relative << ": " << change.dump();
      EXPECT_TRUE(path == "/format_version" || path == "/sound/inner_level") << relative << ": " << change.dump();
    }
  }
}

TEST(RegionFile, WriteThenReadIsTheSameRegion) {
  const ScratchDir dir;
  const RegionResult r = RegionFile::read(source_dir() / kShipped[0]);
  RegionFile::write(r, dir.path() / "region.json");
  EXPECT_EQ(RegionFile::to_json(RegionFile::read(dir.path() / "region.json")), RegionFile::to_json(r));
}

void expect_bad_input_naming(const nlohmann::json& j, const std::string& needle) {
  try {
    RegionFile::from_json(j, "their/region.json");
    FAIL() << "read: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("their/region.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(RegionFile, RefusesANewerVersionAndMissingKeys) {
  const nlohmann::json j = parsed(source_dir() / kShipped[0]);
  nlohmann::json newer = j;
  newer["format_version"] = RegionFile::kFormatVersion + 1;
  expect_bad_input_naming(newer, "newer");
  for (const char* key : {"xi_sound", "sound", "constants", "slices", "verdict"}) {
    nlohmann::json missing = j;
    missing.erase(key);
    expect_bad_input_naming(missing, key);
  }
  nlohmann::json bad_limit = j;
  bad_limit["sound"]["limited_by"] = "the moon";
  expect_bad_input_naming(bad_limit, "the moon");
}

}  // namespace
}  // namespace fbv::test
