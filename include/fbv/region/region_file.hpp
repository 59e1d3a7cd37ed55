// region.json (`fbverify region --out DIR`, read by `simulate --from-region --region-json`): its
// one writer, reader and version (docs/region.md). What is written reads back into the same
// RegionResult; the derived fields (the active target margin, each slice's copy of the
// constants, the descriptions of the norms and of xi) are written for readers and recomputed,
// not read. A file of a newer format_version is refused; one without the key is version 1.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "fbv/region/region.hpp"

namespace fbv {

class RegionFile {
 public:
  static constexpr int kFormatVersion = 1;
  static nlohmann::json to_json(const RegionResult& r);
  // Throws InputError naming `source` for a missing key, a wrong type or a newer version.
  static RegionResult from_json(const nlohmann::json& j, const std::string& source);
  // Throws InputError for unreadable, oversized or malformed files and as from_json does.
  static RegionResult read(const std::filesystem::path& file);
  // Throws InputError if the file cannot be written (no partial file is left).
  static void write(const RegionResult& r, const std::filesystem::path& file);
};

}  // namespace fbv
