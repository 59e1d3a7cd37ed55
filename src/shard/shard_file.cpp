#include "fbv/shard/shard_file.hpp"

#include <initializer_list>

#include <nlohmann/json.hpp>

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"
#include "fbv/io/json_file.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/io/strict_json.hpp"

namespace fbv::shard {

namespace {

using Json = nlohmann::ordered_json;

// ---- writing -------------------------------------------------------------------------------

std::string hex(double x) { return exact_hex(x); }
Json hex_array(const std::vector<double>& xs) {
  Json j = Json::array();
  for (double x : xs) j.push_back(hex(x));
  return j;
}

std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& folder) {
  return std::filesystem::relative(file, std::filesystem::absolute(folder)).generic_string();
}
std::filesystem::path folder_of(const std::filesystem::path& file) {
  return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
}

Json job_json(const ShardJob& job, const char* kind, const std::filesystem::path& file) {
  const std::filesystem::path folder = folder_of(file);
  Json j;
  j["format"] = kShardFormatName;
  j["format_version"] = kShardFormatVersion;
  j["kind"] = kind;
  j["tool_version"] = job.tool_version;
  j["inputs"]["model"] = relative_to(job.model, folder);
  j["inputs"]["gains"] = relative_to(job.gains, folder);
  j["inputs"]["sha256"] = Json::object();
  for (const auto& [path, digest] : job.input_sha256) j["inputs"]["sha256"][relative_to(path, folder)] = digest;
  j["assume_integral"] = job.assume_integral;
  j["shards"] = job.shards;
  j["shard"] = job.shard;
  j["pieces"] = job.pieces;
  j["budget"] = {{"max_boxes", job.max_boxes}, {"max_boxes_per_piece", job.max_boxes_per_piece},
                 {"relative_gap", hex(job.relative_gap)}};
  j["constants"] = Json::array();
  for (const ShardConstant& c : job.constants)
    j["constants"].push_back({{"name", to_string(c.id)},
                              {"incumbent", {{"value", hex(c.incumbent)}, {"witness", hex_array(c.incumbent_witness)}}},
                              {"pieces", c.pieces}});
  return j;
}

Json result_json(const PieceResult& p) {
  const bnb::Result& r = p.result;
  Json parameters = Json::array();
  for (const auto& [name, v] : r.witness_parameters) parameters.push_back({{"name", name}, {"value", hex(v)}});
  // Preorder split dimensions as in certificates: '.' a leaf, 'a' + d a split along side d.
  std::string splits;
  for (auto s : r.cover.splits) splits += s < 0 ? '.' : static_cast<char>('a' + s);
  return {{"constant", to_string(p.id)},
          {"piece", p.piece},
          {"lower", hex(r.lower)},
          {"upper", hex(r.upper)},
          {"witness", hex_array(r.witness)},
          {"witness_parameters", parameters},
          {"status", bnb::to_string(r.status)},
          {"boxes", r.boxes},
          {"seconds", hex(r.seconds)},
          {"cover", {{"splits", splits}, {"leaf_bounds", hex_array(r.cover.leaf_bound)}}}};
}

// ---- reading ---------------------------------------------------------------------------------

using Field = JsonField;

class Reader : public StrictJsonReader {
 public:
  static constexpr const char* kAdvice =
      " (docs/scale-out.md; jobs are written by `fbverify plan-shards`, parts by `fbverify run-shard`)";
  explicit Reader(const std::filesystem::path& file) : StrictJsonReader(file, kAdvice) {}
  std::size_t size(const Field& f) const { return array(f).size(); }
  ConstantId constant_id(const Field& f) const {
    const std::string s = text(f);
    if (const auto id = constant_id_of(s)) return *id;
    fail(f.path, "`" + s + "` is not a constant fbverify certifies");
  }

  // The fields a job and a part share; `kind` the one this file must be.
  ShardJob job(const Json& root, const char* kind, bool with_results) const {
    const Field r{root, ""};
    if (!root.is_object() || !root.contains("format") || root["format"] != kShardFormatName)
      fail("", std::string("not an fbverify shard file (no \"format\": \"") + kShardFormatName + "\")");
    if (!root.contains("format_version") || !root["format_version"].is_number_integer() ||
        root["format_version"].get<long long>() != kShardFormatVersion)
      fail("format_version", "this fbverify reads shard files of format " + std::to_string(kShardFormatVersion) +
                                 ": plan the shards again with it");
    if (!root.contains("kind") || root["kind"] != kind)
      fail("kind", std::string("expected a ") + kind + (std::string(kind) == "job" ? " (written by plan-shards)" : " (written by run-shard)"));
    if (with_results)
      keys(r, {"format", "format_version", "kind", "tool_version", "inputs", "assume_integral", "shards", "shard", "pieces",
               "budget", "constants", "results"});
    else
      keys(r, {"format", "format_version", "kind", "tool_version", "inputs", "assume_integral", "shards", "shard", "pieces",
               "budget", "constants"});
    const std::filesystem::path folder = std::filesystem::absolute(folder_of(file()));
    const auto resolve = [&](const std::string& p) { return (folder / p).lexically_normal(); };
    ShardJob job;
    job.tool_version = text(at(r, "tool_version"));
    const Field inputs = at(r, "inputs");
    keys(inputs, {"model", "gains", "sha256"});
    job.model = resolve(text(at(inputs, "model")));
    job.gains = resolve(text(at(inputs, "gains")));
    const Field hashes = at(inputs, "sha256");
    if (!hashes.j.is_object()) fail(hashes.path, "expected an object {path: hex digest}");
    for (const auto& [path, digest] : hashes.j.items())
      job.input_sha256.emplace_back(resolve(path), text({digest, hashes.path + "." + path}));
    job.assume_integral = boolean(at(r, "assume_integral"));
    job.shards = count(at(r, "shards"));
    job.shard = count(at(r, "shard"));
    job.pieces = count(at(r, "pieces"));
    if (job.shards == 0 || job.shard >= job.shards) fail("shard", "expected 0 <= shard < shards");
    if (job.pieces < job.shards) fail("pieces", "expected at least one piece per shard");
    const Field budget = at(r, "budget");
    keys(budget, {"max_boxes", "max_boxes_per_piece", "relative_gap"});
    job.max_boxes = count(at(budget, "max_boxes"));
    job.max_boxes_per_piece = count(at(budget, "max_boxes_per_piece"));
    job.relative_gap = number(at(budget, "relative_gap"));
    const Field constants = at(r, "constants");
    for (std::size_t i = 0; i < size(constants); ++i) {
      const Field e = at(constants, i);
      keys(e, {"name", "incumbent", "pieces"});
      ShardConstant c;
      c.id = constant_id(at(e, "name"));
      const Field incumbent = at(e, "incumbent");
      keys(incumbent, {"value", "witness"});
      c.incumbent = number(at(incumbent, "value"));
      c.incumbent_witness = numbers(at(incumbent, "witness"));
      const Field pieces = at(e, "pieces");
      for (std::size_t k = 0; k < size(pieces); ++k) {
        c.pieces.push_back(count(at(pieces, k)));
        if (c.pieces.back() >= job.pieces) fail(at(pieces, k).path, "a piece number below `pieces` expected");
      }
      job.constants.push_back(std::move(c));
    }
    return job;
  }

  PieceResult result(const Field& e) const {
    keys(e, {"constant", "piece", "lower", "upper", "witness", "witness_parameters", "status", "boxes", "seconds", "cover"});
    PieceResult p;
    p.id = constant_id(at(e, "constant"));
    p.piece = count(at(e, "piece"));
    bnb::Result& r = p.result;
    r.lower = number(at(e, "lower"));
    r.upper = number(at(e, "upper"));
    r.witness = numbers(at(e, "witness"));
    r.witness_parameters = named_values(at(e, "witness_parameters"));
    const Field status = at(e, "status");
    const std::string s = text(status);
    if (s == bnb::to_string(bnb::Status::kGapReached))
      r.status = bnb::Status::kGapReached;
    else if (s == bnb::to_string(bnb::Status::kBudgetExhausted))
      r.status = bnb::Status::kBudgetExhausted;
    else
      fail(status.path, "expected \"gap_reached\" or \"budget_exhausted\"");
    r.boxes = count(at(e, "boxes"));
    r.seconds = number(at(e, "seconds"));
    const Field cover = at(e, "cover");
    keys(cover, {"splits", "leaf_bounds"});
    const Field splits = at(cover, "splits");
    for (char ch : text(splits)) {
      if (ch != '.' && (ch < 'a' || ch > 'z')) fail(splits.path, std::string("`") + ch + "` is neither '.' (a leaf) nor a coordinate's letter");
      r.cover.splits.push_back(ch == '.' ? -1 : static_cast<std::int16_t>(ch - 'a'));
    }
    r.cover.leaf_bound = numbers(at(cover, "leaf_bounds"));
    return p;
  }

  Json parse() const {
    return parse_json_without_duplicate_keys(read_input_file(file(), kMaxCertificateFileBytes, "shard file"), file(), kAdvice);
  }

  template <class Read>
  auto guarded(Read read) const {
    try {
      return read();
    } catch (const Json::exception& e) {  // out-of-range indices and the like: still a field error
      fail("", std::string("malformed shard file: ") + e.what());
    }
  }
};

}  // namespace

ShardJob ShardFile::read_job(const std::filesystem::path& file) {
  const Reader reader(file);
  const Json root = reader.parse();
  return reader.guarded([&] { return reader.job(root, "job", false); });
}

ShardPart ShardFile::read_part(const std::filesystem::path& file) {
  const Reader reader(file);
  const Json root = reader.parse();
  return reader.guarded([&] {
    ShardPart part{reader.job(root, "part", true), {}};
    const Field results = reader.at(Field{root, ""}, "results");
    for (std::size_t i = 0; i < reader.size(results); ++i) part.results.push_back(reader.result(reader.at(results, i)));
    return part;
  });
}

void ShardFile::write(const ShardJob& job, const std::filesystem::path& file) {
  write_output_file(file, job_json(job, "job", file).dump(1) + "\n", "shard job");
}

void ShardFile::write(const ShardPart& part, const std::filesystem::path& file) {
  Json j = job_json(part.job, "part", file);
  j["results"] = Json::array();
  for (const PieceResult& p : part.results) j["results"].push_back(result_json(p));
  write_output_file(file, j.dump(1) + "\n", "shard part");
}

}  // namespace fbv::shard
