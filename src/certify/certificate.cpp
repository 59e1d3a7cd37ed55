#include "fbv/certify/certificate.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"
#include "fbv/version.hpp"

namespace fbv {
namespace {

// Doubles as C99 hex floats: exact, and able to say "inf".
std::string exact(double x) {
  char t[40];
  std::snprintf(t, sizeof t, "%a", x);
  return t;
}

nlohmann::json exact_interval(const Interval& x) { return {exact(x.lower()), exact(x.upper())}; }

nlohmann::json cover_json(const CertifiedConstant& c) {
  nlohmann::json j;
  j["coordinates"] = c.cover_coordinates;
  j["minimizing"] = c.cover.minimizing;
  nlohmann::json domain = nlohmann::json::array();
  for (const Interval& d : c.cover.domain) domain.push_back(exact_interval(d));
  j["domain"] = domain;
  // Preorder split dimensions, one character each: '.' a leaf, 'a' + d a split along side d.
  std::string splits;
  for (auto s : c.cover.splits) splits += s < 0 ? '.' : static_cast<char>('a' + s);
  j["splits"] = splits;
  nlohmann::json bounds = nlohmann::json::array();
  for (double b : c.cover.leaf_bound) bounds.push_back(exact(b));
  j["leaf_bounds"] = bounds;
  return j;
}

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
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) {
    char t[3];
    std::snprintf(t, sizeof t, "%02x", digest[i]);
    hex += t;
  }
  return hex;
}

nlohmann::json make_certificate(const CertificateInputs& in, const std::filesystem::path& certificate_file) {
  const std::filesystem::path folder = certificate_file.parent_path().empty() ? "." : certificate_file.parent_path();
  nlohmann::json j;
  j["fbverify_certificate"] = kCertificateFormat;
  j["tool_version"] = kVersion;
  j["verdict"] = to_string(in.verdict);
  j["transcendental_assumption"] = kTranscendentalAssumption;
  std::vector<std::filesystem::path> files = in.robot.input_files;
  files.push_back(in.gains.file);
  j["inputs"]["model"] = relative_to(in.robot.model_file, folder);
  j["inputs"]["gains"] = relative_to(in.gains.file, folder);
  for (const auto& f : files) j["inputs"]["sha256"][relative_to(f, folder)] = sha256_of_file(f);
  for (const auto& c : in.robot.coordinates) j["domain"][c.name] = exact_interval(c.range);
  j["alpha"] = exact_interval(in.alpha);
  j["alpha_chosen_by_fbverify"] = in.alpha_chosen;
  for (const auto& c : in.constants.constants) {
    nlohmann::json& e = j["constants"][c.name];
    e["sense"] = c.sense == Sense::kSupremum ? "supremum" : "infimum";
    e["enclosure"] = {exact(c.lower), exact(c.upper)};
    e["valid"] = c.valid;
    e["status"] = bnb::to_string(c.status);
    for (const auto& [coordinate, v] : c.witness) e["witness"][coordinate] = exact(v);
    if (!c.note.empty()) e["note"] = c.note;
    e["cover"] = cover_json(c);
  }
  for (const auto& r : in.conditions)
    j["conditions"].push_back({{"id", r.id}, {"truth", to_string(r.truth)}, {"decides", r.decides},
                               {"value", exact_interval(r.value)}, {"threshold", exact_interval(r.threshold)},
                               {"margin", exact_interval(r.margin)}});
  return j;
}

}  // namespace fbv
