#include "fbv/conditions/certificate.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"
#include "fbv/io/json_file.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/io/strict_json.hpp"
#include "fbv/version.hpp"

namespace fbv {

const char* const kCertificateScope =
    "The verdict holds for the PID of the gains file, with this alpha, on the declared domain D of the model only: "
    "every constant is a supremum or infimum over D. k_x bounds the equilibria whose passive part lies inside the "
    "passive domain (a cover leaf that could hold one on its boundary makes k_x unproven); equilibria outside the "
    "passive domain are not considered.";

namespace {

using Json = nlohmann::ordered_json;


// ---- writing -------------------------------------------------------------------------------

// Doubles as C99 hex floats: exact, and able to say "inf".
std::string hex(double x) { return exact_hex(x); }
Json hex_pair(double lo, double hi) { return Json::array({hex(lo), hex(hi)}); }
Json hex_interval(const Interval& x) { return hex_pair(x.lower(), x.upper()); }

const char* sense_name(Sense s) { return s == Sense::kSupremum ? "supremum" : "infimum"; }

Json cover_json(const CertificateConstant& c) {
  Json j;
  j["coordinates"] = c.cover_coordinates;
  j["minimizing"] = c.cover.minimizing;
  Json domain = Json::array();
  for (const Interval& d : c.cover.domain) domain.push_back(hex_interval(d));
  j["domain"] = domain;
  // Preorder split dimensions, one character each: '.' a leaf, 'a' + d a split along side d.
  std::string splits;
  for (auto s : c.cover.splits) splits += s < 0 ? '.' : static_cast<char>('a' + s);
  j["splits"] = splits;
  Json bounds = Json::array();
  for (double b : c.cover.leaf_bound) bounds.push_back(hex(b));
  j["leaf_bounds"] = bounds;
  return j;
}

// ---- reading ---------------------------------------------------------------------------------

using Field = JsonField;

class Reader : public StrictJsonReader {
 public:
  static constexpr const char* kAdvice =
      " (docs/certificate-format.md; a certificate is written by `fbverify --certify GAINS --cert FILE`)";
  explicit Reader(const std::filesystem::path& file)
      : StrictJsonReader(file, kAdvice,
                         ": a certificate of format " + std::to_string(kCertificateFormatVersion) +
                             " has none; it was edited or written by another tool") {}

  Sense sense(const Field& f) const {
    const std::string s = text(f);
    if (s == "supremum") return Sense::kSupremum;
    if (s == "infimum") return Sense::kInfimum;
    fail(f.path, "expected \"supremum\" or \"infimum\"");
  }
  Truth truth(const Field& f) const {
    const std::string s = text(f);
    for (Truth t : {Truth::kHolds, Truth::kViolated, Truth::kUndecided})
      if (s == to_string(t)) return t;
    fail(f.path, "expected \"holds\", \"violated\" or \"undecided\"");
  }
  ConstantId constant_id(const Field& f) const {
    const std::string s = text(f);
    if (const auto id = constant_id_of(s)) return *id;
    fail(f.path, "`" + s + "` is not a constant fbverify certifies");
  }
  ConditionId condition_id(const Field& f) const {
    const std::string s = text(f);
    for (ConditionId id : kConditionIds)
      if (s == to_string(id)) return id;
    fail(f.path, "expected a condition of (45)-(50): \"45\", \"46\", \"46-printed\", \"47\", \"48\", \"49\" or \"50\"");
  }
  Verdict verdict(const Field& f) const {
    const std::string s = text(f);
    for (Verdict v : {Verdict::kCertified, Verdict::kNotCertified, Verdict::kInconclusive})
      if (s == to_string(v)) return v;
    fail(f.path, "expected \"certified\", \"not_certified\" or \"inconclusive\"");
  }

  bnb::Cover cover(const Field& f, std::vector<std::string>& coordinates) const {
    keys(f, {"coordinates", "minimizing", "domain", "splits", "leaf_bounds"});
    bnb::Cover c;
    const Field names = at(f, "coordinates");
    for (std::size_t i = 0; i < array(names).size(); ++i) coordinates.push_back(text(at(names, i)));
    c.minimizing = boolean(at(f, "minimizing"));
    const Field domain = at(f, "domain");
    for (std::size_t i = 0; i < array(domain).size(); ++i) c.domain.push_back(interval(at(domain, i)));
    if (c.domain.size() != coordinates.size()) fail(domain.path, "one range per coordinate of `coordinates` expected");
    const Field splits = at(f, "splits");
    for (char ch : text(splits)) {
      const bool split = ch >= 'a' && ch < 'a' + static_cast<int>(c.domain.size());
      if (ch != '.' && !split) fail(splits.path, std::string("`") + ch + "` is neither '.' (a leaf) nor a coordinate's letter");
      c.splits.push_back(ch == '.' ? -1 : static_cast<std::int16_t>(ch - 'a'));
    }
    const Field bounds = at(f, "leaf_bounds");
    for (std::size_t i = 0; i < array(bounds).size(); ++i) c.leaf_bound.push_back(number(at(bounds, i)));
    return c;
  }

  Certificate certificate(const Json& root) const {
    const Field r{root, ""};
    if (!root.is_object() || !root.contains("format") || !root["format"].is_string() || root["format"] != kCertificateFormatName) {
      if (root.is_object() && root.contains("fbverify_certificate"))
        fail("", "a certificate of format 1 (fbverify 0.1): this fbverify reads format " +
                     std::to_string(kCertificateFormatVersion) + "; certify again to write one");
      fail("", "not an fbverify certificate (no \"format\": \"" + std::string(kCertificateFormatName) + "\")");
    }
    if (!root.contains("format_version")) fail("", "missing field `format_version`");
    const Field version = at(r, "format_version");
    if (!version.j.is_number_integer() || version.j.get<long long>() != kCertificateFormatVersion)
      fail(version.path, "this fbverify reads certificates of format " + std::to_string(kCertificateFormatVersion) +
                             "; this one is of another: check it with the fbverify that wrote it, or certify again");
    keys(r, {"format", "format_version", "tool_version", "transcendental_assumption", "scope", "inputs", "domain", "alpha",
             "assume_integral", "constants", "conditions", "verdict"});
    Certificate c;
    c.tool_version = text(at(r, "tool_version"));
    c.transcendental_assumption = text(at(r, "transcendental_assumption"));
    c.scope = text(at(r, "scope"));
    const Field inputs = at(r, "inputs");
    keys(inputs, {"model", "gains", "sha256"});
    c.model = text(at(inputs, "model"));
    c.gains = text(at(inputs, "gains"));
    const Field hashes = at(inputs, "sha256");
    if (!hashes.j.is_object()) fail(hashes.path, "expected an object {path: hex digest}");
    for (const auto& [path, digest] : hashes.j.items()) c.input_sha256.emplace_back(path, text({digest, hashes.path + "." + path}));
    const Field domain = at(r, "domain");
    for (std::size_t i = 0; i < array(domain).size(); ++i) {
      const Field d = at(domain, i);
      keys(d, {"name", "range"});
      c.domain.emplace_back(text(at(d, "name")), interval(at(d, "range")));
    }
    const Field alpha = at(r, "alpha");
    keys(alpha, {"value", "chosen_by_fbverify"});
    c.alpha = interval(at(alpha, "value"));
    c.alpha_chosen = boolean(at(alpha, "chosen_by_fbverify"));
    c.assume_integral = boolean(at(r, "assume_integral"));
    const Field constants = at(r, "constants");
    for (std::size_t i = 0; i < array(constants).size(); ++i) {
      const Field e = at(constants, i);
      keys(e, {"name", "sense", "enclosure", "valid", "witness", "cover"});
      CertificateConstant k;
      k.id = constant_id(at(e, "name"));
      k.sense = sense(at(e, "sense"));
      const Interval enclosure = interval(at(e, "enclosure"));
      k.lower = enclosure.lower();
      k.upper = enclosure.upper();
      k.valid = boolean(at(e, "valid"));
      k.witness = named_values(at(e, "witness"));
      k.cover = cover(at(e, "cover"), k.cover_coordinates);
      c.constants.push_back(std::move(k));
    }
    const Field conditions = at(r, "conditions");
    for (std::size_t i = 0; i < array(conditions).size(); ++i) {
      const Field e = at(conditions, i);
      keys(e, {"id", "truth", "decides", "value", "threshold", "margin"});
      c.conditions.push_back({condition_id(at(e, "id")), truth(at(e, "truth")), boolean(at(e, "decides")), interval(at(e, "value")),
                              interval(at(e, "threshold")), interval(at(e, "margin"))});
    }
    c.verdict = verdict(at(r, "verdict"));
    return c;
  }
};

std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& folder) {
  return std::filesystem::relative(std::filesystem::absolute(file), std::filesystem::absolute(folder)).generic_string();
}

}  // namespace

std::string sha256_of_file(const std::filesystem::path& file) {
  const std::string bytes = read_input_file(file, kMaxModelFileBytes, "input file");
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr);
  EVP_DigestUpdate(ctx, bytes.data(), bytes.size());
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(ctx, digest, &length);
  EVP_MD_CTX_free(ctx);
  std::string hex_digest;
  for (unsigned int i = 0; i < length; ++i) {
    char t[3];
    std::snprintf(t, sizeof t, "%02x", digest[i]);
    hex_digest += t;
  }
  return hex_digest;
}

Certificate CertificateFile::read(const std::filesystem::path& file) {
  const Reader reader(file);
  const std::string text = read_input_file(file, kMaxCertificateFileBytes, "certificate");
  try {
    return reader.certificate(parse_json_without_duplicate_keys(text, file, Reader::kAdvice));
  } catch (const Json::exception& e) {  // out-of-range indices and the like: still a field error
    reader.fail("", std::string("malformed certificate: ") + e.what());
  }
}

std::string CertificateFile::to_text(const Certificate& c) {
  Json j;
  j["format"] = kCertificateFormatName;
  j["format_version"] = kCertificateFormatVersion;
  j["tool_version"] = c.tool_version;
  j["transcendental_assumption"] = c.transcendental_assumption;
  j["scope"] = c.scope;
  j["verdict"] = to_string(c.verdict);
  j["inputs"]["model"] = c.model;
  j["inputs"]["gains"] = c.gains;
  j["inputs"]["sha256"] = Json::object();
  for (const auto& [path, digest] : c.input_sha256) j["inputs"]["sha256"][path] = digest;
  j["domain"] = Json::array();
  for (const auto& [name, range] : c.domain) j["domain"].push_back({{"name", name}, {"range", hex_interval(range)}});
  j["alpha"] = {{"value", hex_interval(c.alpha)}, {"chosen_by_fbverify", c.alpha_chosen}};
  j["assume_integral"] = c.assume_integral;
  j["conditions"] = Json::array();
  for (const auto& r : c.conditions)
    j["conditions"].push_back({{"id", to_string(r.id)}, {"truth", to_string(r.truth)}, {"decides", r.decides},
                               {"value", hex_interval(r.value)}, {"threshold", hex_interval(r.threshold)},
                               {"margin", hex_interval(r.margin)}});
  j["constants"] = Json::array();
  for (const auto& k : c.constants) {
    Json witness = Json::array();
    for (const auto& [name, v] : k.witness) witness.push_back({{"name", name}, {"value", hex(v)}});
    j["constants"].push_back({{"name", to_string(k.id)}, {"sense", sense_name(k.sense)}, {"enclosure", hex_pair(k.lower, k.upper)},
                              {"valid", k.valid}, {"witness", witness}, {"cover", cover_json(k)}});
  }
  return j.dump(1) + "\n";
}

void CertificateFile::write(const Certificate& c, const std::filesystem::path& file) {
  write_output_file(file, to_text(c), "certificate");
}

std::vector<std::pair<std::string, std::filesystem::path>> certified_inputs(const RobotModel& robot, const Gains& gains,
                                                                            const std::filesystem::path& certificate_folder) {
  std::vector<std::pair<std::string, std::filesystem::path>> inputs;
  std::vector<std::filesystem::path> files = robot.input_files;
  files.push_back(gains.file);
  for (const auto& f : files) {
    const std::string p = relative_to(f, certificate_folder);
    if (std::none_of(inputs.begin(), inputs.end(), [&](const auto& i) { return i.first == p; })) inputs.emplace_back(p, f);
  }
  return inputs;
}

Certificate make_certificate(const CertificateInputs& in, const std::filesystem::path& certificate_file) {
  const std::filesystem::path folder = certificate_file.parent_path().empty() ? "." : certificate_file.parent_path();
  Certificate c;
  c.tool_version = kVersion;
  c.transcendental_assumption = kTranscendentalAssumption;
  c.scope = kCertificateScope;
  c.model = relative_to(in.robot.model_file, folder);
  c.gains = relative_to(in.gains.file, folder);
  for (const auto& [p, f] : certified_inputs(in.robot, in.gains, folder)) c.input_sha256.emplace_back(p, sha256_of_file(f));
  for (const auto& coordinate : in.robot.coordinates) c.domain.emplace_back(coordinate.name, coordinate.range);
  c.alpha = in.alpha;
  c.alpha_chosen = in.alpha_chosen;
  c.assume_integral = in.gains.assume_integral;
  for (const ConstantId id : constants_the_conditions_use()) {
    const CertifiedConstant& k = in.constants.get(id);
    c.constants.push_back({k.id, k.sense(), k.lower, k.upper, k.valid, k.witness, k.cover_coordinates, k.cover});
  }
  for (const auto& r : in.conditions) c.conditions.push_back({r.id, r.truth, r.decides, r.value, r.threshold, r.margin});
  c.verdict = in.verdict;
  return c;
}

}  // namespace fbv
