// The job and part files of a sharded certification (docs/scale-out.md): a versioned JSON
// document. ShardFile is their one owner, as CertificateFile is of certificates: it writes, reads
// and versions the format. A job says what one worker searches (the inputs and their SHA-256, the
// plan's N and M, the budget, per constant the shared incumbent and this shard's pieces); a part
// is its job plus the raw search result of each of those pieces. Doubles are C99 hex floats
// (exact). Reading is strict: an unknown or missing field, a duplicate key, a wrong type, a number
// that is not an exact hex double: an InputError naming the file and the field.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fbv/bnb/result.hpp"
#include "fbv/problems/constant_id.hpp"

namespace fbv::shard {

inline constexpr const char* kShardFormatName = "fbverify-shard";  // its "format" field
inline constexpr int kShardFormatVersion = 1;

struct ShardConstant {
  ConstantId id = ConstantId::kLambdaMaxH;
  // A point of the problem's domain and the objective's value there (in the objective's terms,
  // as the search's Options::incumbent): a claim every worker prunes with, and merge re-evaluates.
  std::vector<double> incumbent_witness;
  double incumbent = 0;
  std::vector<std::size_t> pieces;  // this shard's, ascending
};

struct ShardJob {
  std::string tool_version;
  // In memory absolute; in the file relative to its folder (generic form).
  std::filesystem::path model, gains;
  std::vector<std::pair<std::filesystem::path, std::string>> input_sha256;  // file -> lowercase hex
  bool assume_integral = false;
  std::size_t shards = 1, shard = 0, pieces = 1;
  std::size_t max_boxes = 1;            // per constant, as --max-boxes: merge's budget for the k_x-ball minima
  std::size_t max_boxes_per_piece = 1;  // max(1, max_boxes / pieces)
  double relative_gap = 1e-3;
  std::vector<ShardConstant> constants;
};

// One piece's search, in the objective's terms as maximize() and minimize() return it. The
// cover's domain is not stored: it is the piece's box, re-derived from the plan.
struct PieceResult {
  ConstantId id = ConstantId::kLambdaMaxH;
  std::size_t piece = 0;
  bnb::Result result;
};

struct ShardPart {
  ShardJob job;
  std::vector<PieceResult> results;
};

class ShardFile {
 public:
  // Throw InputError (the file, the field) for anything that is not a job (a part) of
  // kShardFormatVersion, and for unreadable, special or oversized files.
  static ShardJob read_job(const std::filesystem::path& file);
  static ShardPart read_part(const std::filesystem::path& file);
  // Paths are written relative to `file`'s folder. Throw InputError if the file cannot be written.
  static void write(const ShardJob& job, const std::filesystem::path& file);
  static void write(const ShardPart& part, const std::filesystem::path& file);
};

}  // namespace fbv::shard
