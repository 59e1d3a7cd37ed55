// The checker trusts nothing in a certificate but the proof. Starting from fresh honest
// certificates (certified, not certified, inconclusive, and one whose k_x is not proven), every
// forgery below is rejected: it does not replay (exit_code::kCertificateRejected), or it is not
// a certificate at all (InputError, exit 3). The first group are the reported ways a text editor
// turned an honest certificate into one the old checker passed as CERTIFIED; then one forgery
// per kind of field. Each runs with the default elementary functions and with MPFI's
// (`check --exact`).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "fbv/conditions/certificate.hpp"
#include "fbv/certify/sweep.hpp"
#include "fbv/checker/check.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

fs::path source_dir() {
  const char* env = std::getenv("FBV_SOURCE_DIR");
  return env ? fs::path(env) : fs::path(__FILE__).parent_path().parent_path().parent_path();
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string hex(double x) {
  char t[40];
  std::snprintf(t, sizeof t, "%a", x);
  return t;
}
double from_hex(const Json& s) { return std::strtod(s.get<std::string>().c_str(), nullptr); }
std::string fmt_radius(double r) {
  char t[40];
  std::snprintf(t, sizeof t, "%.17g", r);
  return t;
}

// The honest certificates, each in its own copy of the models' folders.
enum class Honest { kCertified, kNotCertified, kInconclusive, kUnprovenKx };

struct Outcome {
  bool malformed = false;  // InputError: not a certificate
  std::string message;
  CheckReport report;
};

class Tampering : public ::testing::TestWithParam<bool> {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs these tests as parallel processes.
    dir_ = fs::temp_directory_path() / ("fbv_tampering_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(source_dir() / "models/rover", dir_ / "rover");
    fs::copy(source_dir() / "models/planar", dir_ / "planar");
    // The inconclusive gains (alpha 0.5, K_P 70, K_I 25, K_D 16 on the small-passive
    // rover) and the planar model with q_R in [-0.1, 0.1], whose equilibria leave the passive
    // domain (k_x is not proven: inconclusive).
    std::ofstream(dir_ / "rover/gains-inconclusive.yaml") << "model: model-small-passive.yaml\nalpha: 0.5\nK_P: 70\nK_I: 25\nK_D: 16\n";
    std::string planar = text_of(dir_ / "planar/model-pitch-1.4.yaml");
    planar.replace(planar.find("range: [-1.4, 1.4]"), 18, "range: [-0.1, 0.1]");
    std::ofstream(dir_ / "planar/model-pitch-0.1.yaml") << planar;
    std::ofstream(dir_ / "planar/gains-pitch-0.1.yaml") << "model: model-pitch-0.1.yaml\nalpha: 0.8\nK_P: 193\nK_I: 45\nK_D: 51.7\n";
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static void make(Honest which, const std::string& gains_file, std::size_t boxes) {
    const RobotModel robot = load_robot_model(dir_ / fs::path(gains_file).parent_path() / *model_path_of_gains(dir_ / gains_file));
    const Gains gains = load_gains(dir_ / gains_file, robot);
    ConstantsOptions o;
    o.max_boxes = boxes;
    const GainsVerdict v = certify_gains(robot, gains, o);
    const fs::path file = dir_ / fs::path(gains_file).parent_path() / "c.json";
    honest_[which] = Json::parse(CertificateFile::to_text(
        make_certificate({robot, gains, v.report, v.alpha_enclosure, v.alpha_chosen, v.conditions, v.verdict}, file)));
    folder_[which] = file.parent_path();
  }

  // Writes `cert` in the honest one's folder and checks it.
  Outcome check(Honest which, const Json& cert) const {
    const fs::path file = folder(which) / "c.json";
    std::ofstream(file) << cert.dump(1);
    return check_file(file);
  }
  Outcome check_file(const fs::path& file) const {
    Outcome o;
    try {
      o.report = check_certificate(file, {.exact = GetParam()});
    } catch (const InputError& e) {
      o.malformed = true;
      o.message = e.what();
    }
    EXPECT_EQ(&elementary_backend(), &libm_backend());
    return o;
  }
  // Made on first use: ctest runs every test in a process of its own.
  static Json honest(Honest which) {
    if (!honest_.count(which)) {
      switch (which) {
        case Honest::kCertified: make(which, "rover/gains-certified.yaml", 2000); break;
        case Honest::kNotCertified: make(which, "planar/gains-paper-pitch-1.4.yaml", 1000); break;
        case Honest::kInconclusive: make(which, "rover/gains-inconclusive.yaml", 300); break;
        case Honest::kUnprovenKx: make(which, "planar/gains-pitch-0.1.yaml", 1000); break;
      }
    }
    return honest_.at(which);
  }
  static fs::path folder(Honest which) {
    honest(which);
    return folder_.at(which);
  }

  static inline fs::path dir_;
  static inline std::map<Honest, Json> honest_;
  static inline std::map<Honest, fs::path> folder_;
};

Json& constant(Json& cert, const std::string& name) {
  for (auto& c : cert["constants"])
    if (c["name"] == name) return c;
  throw std::logic_error("no constant " + name);
}
Json& condition(Json& cert, const std::string& id) {
  for (auto& c : cert["conditions"])
    if (c["id"] == id) return c;
  throw std::logic_error("no condition " + id);
}
// Marks every condition in `ids` as holding and the verdict as certified.
void claim_certified(Json& cert, std::initializer_list<const char*> ids) {
  for (const char* id : ids) condition(cert, id)["truth"] = "holds";
  cert["verdict"] = "certified";
}

void expect_rejected(const Outcome& o, const std::string& failure_mentions) {
  ASSERT_FALSE(o.malformed) << o.message;
  EXPECT_FALSE(o.report.replays());
  EXPECT_EQ(exit_code_of(o.report), exit_code::kCertificateRejected);
  bool mentioned = false;
  for (const auto& f : o.report.failed) mentioned = mentioned || f.find(failure_mentions) != std::string::npos;
  EXPECT_TRUE(mentioned) << "no failure mentions '" << failure_mentions << "'; failures:\n"
                         << [&] {
                              std::string s;
                              for (const auto& f : o.report.failed) s += "  " + f + "\n";
                              return s;
                            }();
}

void expect_malformed(const Outcome& o, const std::string& mentions) {
  EXPECT_TRUE(o.malformed) << "expected an InputError";
  EXPECT_NE(o.message.find(mentions), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("c.json"), std::string::npos) << "the message names the file: " << o.message;
}

// ---- honest certificates ------------------------------------------------------------------

TEST_P(Tampering, HonestCertificatesReplayWithTheirVerdictsExitCode) {
  const std::pair<Honest, int> expected[] = {{Honest::kCertified, exit_code::kSuccess},
                                             {Honest::kNotCertified, exit_code::kNotCertified},
                                             {Honest::kInconclusive, exit_code::kInconclusive},
                                             {Honest::kUnprovenKx, exit_code::kInconclusive}};
  for (const auto& [which, code] : expected) {
    const Outcome o = check(which, honest(which));
    ASSERT_FALSE(o.malformed) << o.message;
    for (const auto& f : o.report.failed) ADD_FAILURE() << f;
    EXPECT_EQ(exit_code_of(o.report), code) << "a gate passes only a replayed certified verdict";
  }
}

// ---- the reported forgeries ---------------------------------------------------------------

// k_g declared an infimum with a one-leaf minimising cover, enclosure [-inf, 20.7], the witness
// at q_B = pi/2, (46) and the verdict marked as holding: the old checker took the sense from the
// file and printed "verdict re-derived: certified".
TEST_P(Tampering, SenseIsTheProblemsNotTheFiles) {
  Json c = honest(Honest::kNotCertified);
  Json& k = constant(c, "k_g");
  k["sense"] = "infimum";
  k["enclosure"] = {"-inf", hex(20.7)};
  k["cover"]["minimizing"] = true;
  k["cover"]["splits"] = ".";
  k["cover"]["leaf_bounds"] = {"-inf"};
  for (auto& w : k["witness"]) w["value"] = w["name"] == "q_B" ? hex(M_PI / 2) : "0x0p+0";
  claim_certified(c, {"46"});
  expect_rejected(check(Honest::kNotCertified, c), "k_g: the certificate does not call it a supremum");
}

// A shorter domain made the replay read past the box.
TEST_P(Tampering, DomainMustBeTheModelsExactly) {
  Json c = honest(Honest::kNotCertified);
  c["domain"].erase(c["domain"].size() - 1);
  expect_rejected(check(Honest::kNotCertified, c), "domain is the model's");
  Json d = honest(Honest::kNotCertified);
  std::swap(d["domain"][0], d["domain"][1]);  // reordered coordinates
  expect_rejected(check(Honest::kNotCertified, d), "domain is the model's");
}

// q_R in [-0.1, 0.1]: k_x is not proven and --certify is inconclusive. `valid: true` and
// (48)-(50) marked as holding passed the old checker.
TEST_P(Tampering, KxValidityIsRecomputedFromTheCover) {
  Json c = honest(Honest::kUnprovenKx);
  ASSERT_FALSE(constant(c, "k_x")["valid"].get<bool>());
  constant(c, "k_x")["valid"] = true;
  claim_certified(c, {"48", "49", "50"});
  expect_rejected(check(Honest::kUnprovenKx, c), "which the certificate's `valid: true` contradicts");
}

// The gains file gives alpha 0.5: a certificate written with alpha 0.6 certified it.
TEST_P(Tampering, AlphaIsTheGainsFilesWhenItGivesOne) {
  Json c = honest(Honest::kInconclusive);
  c["alpha"]["value"] = {hex(0.6), hex(0.6)};
  expect_rejected(check(Honest::kInconclusive, c), "alpha is the gains file's");
  Json d = honest(Honest::kInconclusive);
  d["alpha"]["chosen_by_fbverify"] = true;
  expect_rejected(check(Honest::kInconclusive, d), "alpha is the gains file's");
}

// k_g's cover over the 3 passive coordinates only, one leaf: the replay read past the box and
// "proved" k_g <= 9.3; an empty cover domain crashed.
TEST_P(Tampering, CoverOfFewerDimensionsThanItsProblem) {
  Json c = honest(Honest::kNotCertified);
  Json& cover = constant(c, "k_g")["cover"];
  Json fewer = Json::array(), names = Json::array();
  for (int i = 0; i < 2; ++i) fewer.push_back(cover["domain"][i]), names.push_back(cover["coordinates"][i]);  // the passive ones
  cover["domain"] = fewer;
  cover["coordinates"] = names;
  cover["splits"] = ".";
  cover["leaf_bounds"] = {hex(9.3)};
  expect_rejected(check(Honest::kNotCertified, c), "k_g: the cover's domain is not the constant's");
  Json d = honest(Honest::kNotCertified);
  constant(d, "k_g")["cover"]["domain"] = Json::array();
  constant(d, "k_g")["cover"]["coordinates"] = Json::array();
  constant(d, "k_g")["cover"]["splits"] = ".";
  expect_rejected(check(Honest::kNotCertified, d), "k_g: the cover's domain is not the constant's");
}

TEST_P(Tampering, HashTableNamesExactlyTheFilesTheLoadersRead) {
  const Json base = honest(Honest::kCertified);
  Json removed = base;  // the suspension file's entry removed
  for (auto it = removed["inputs"]["sha256"].begin(); it != removed["inputs"]["sha256"].end(); ++it)
    if (it.key().find("suspension") != std::string::npos) {
      removed["inputs"]["sha256"].erase(it);
      break;
    }
  expect_rejected(check(Honest::kCertified, removed), "is read by the loaders but not hashed");
  Json emptied = base;
  emptied["inputs"]["sha256"] = Json::object();
  expect_rejected(check(Honest::kCertified, emptied), "is not among the hashed inputs");
  // The gains pointed at another (hashed, unchanged) file: the certified gains are not these.
  Json other = base;
  other["inputs"]["gains"] = "gains-paper-tuned.yaml";
  other["inputs"]["sha256"]["gains-paper-tuned.yaml"] = sha256_of_file(folder(Honest::kCertified) / "gains-paper-tuned.yaml");
  expect_rejected(check(Honest::kCertified, other), "is hashed but neither the model nor the gains loader reads it");
  // A device hung the old checker: it is refused before it is opened.
  Json device = base;
  device["inputs"]["sha256"]["/dev/zero"] = std::string(64, '0');
  expect_rejected(check(Honest::kCertified, device), "not a regular file");
  fs::create_symlink("/dev/zero", folder(Honest::kCertified) / "zero-link");
  Json link = base;
  link["inputs"]["sha256"]["zero-link"] = std::string(64, '0');
  expect_rejected(check(Honest::kCertified, link), "not a regular file");
  fs::remove(folder(Honest::kCertified) / "zero-link");
}

TEST_P(Tampering, WitnessMustLieInItsConstantsDomain) {
  Json c = honest(Honest::kNotCertified);
  constant(c, "lambda_max_H")["witness"][1]["value"] = hex(3.0);  // q_R = 3 rad, outside [-1.4, 1.4]
  expect_rejected(check(Honest::kNotCertified, c), "lambda_max_H: the witness does not name the constant's coordinates");
}

// Under --exact the minima over ||x_p|| <= k_x are replayed over the larger of the claimed and
// the re-derived k_x: a claim a few ulps below the re-derived bound (accepted within 1e-12)
// must not shrink the ball the conditions rely on.
TEST_P(Tampering, BallOfTheMinimaIsTheLargerKx) {
  Json c = honest(Honest::kNotCertified);
  Json& kx = constant(c, "k_x");
  const double proven = from_hex(kx["enclosure"][1]);
  kx["enclosure"][1] = hex(next_down(next_down(proven)));
  const Outcome o = check(Honest::kNotCertified, c);
  if (!GetParam()) {
    expect_rejected(o, "k_x: a supremum");  // the fast replay must reproduce the claim bit for bit
    return;
  }
  ASSERT_FALSE(o.malformed) << o.message;
  for (const auto& f : o.report.failed) ADD_FAILURE() << f;
  bool over_proven = false;
  for (const auto& p : o.report.passed)
    over_proven = over_proven || (p.rfind("min_lambda_min_K_s", 0) == 0 && p.find(fmt_radius(proven)) != std::string::npos);
  EXPECT_TRUE(over_proven) << "the minima were not replayed over ||x_p|| <= the re-derived k_x " << fmt_radius(proven);
}

// Under --exact a re-derived bound a little tighter than the claimed one (MPFI's narrower ranges
// through cancellations) confirms it; a looser one only within 1e-12; the fast replay neither.
TEST_P(Tampering, ExactReplayAcceptsSlightlyTighterReDerivationsOnly) {
  const auto scaled = [](double f) {
    Json c = honest(Honest::kNotCertified);
    Json& k = constant(c, "lambda_max_H");
    for (auto& b : k["cover"]["leaf_bounds"]) b = hex(from_hex(b) * f);
    k["enclosure"][1] = hex(from_hex(k["enclosure"][1]) * f);
    return c;
  };
  const Outcome looser_claim = check(Honest::kNotCertified, scaled(1 + 1e-9));
  if (!GetParam()) {
    expect_rejected(looser_claim, "recorded leaf bounds differ");
  } else {
    ASSERT_FALSE(looser_claim.malformed) << looser_claim.message;
    for (const auto& f : looser_claim.report.failed) ADD_FAILURE() << f;
    bool confirmed = false;
    for (const auto& p : looser_claim.report.passed)
      confirmed = confirmed || (p.rfind("lambda_max_H", 0) == 0 && p.find("confirms the claim") != std::string::npos);
    EXPECT_TRUE(confirmed) << "the replay did not say that the re-derived lambda_max_H confirms the claim";
  }
  expect_rejected(check(Honest::kNotCertified, scaled(1 - 1e-9)), "recorded leaf bounds differ");
  expect_rejected(check(Honest::kNotCertified, scaled(1 + 1e-5)), "recorded leaf bounds differ");
}

// Not a certificate: exit 3 with the file and the field.
TEST_P(Tampering, MalformedCertificatesAreInputErrorsNamingTheField) {
  const Json base = honest(Honest::kCertified);
  Json type = base;
  constant(type, "k_g")["enclosure"] = 12.5;
  expect_malformed(check(Honest::kCertified, type), "field `constants[1].enclosure`");
  Json missing = base;
  missing.erase("verdict");
  expect_malformed(check(Honest::kCertified, missing), "missing field `verdict`");
  Json reversed = base;
  constant(reversed, "k_g")["enclosure"] = {hex(20.0), hex(10.0)};
  expect_malformed(check(Honest::kCertified, reversed), "lower end above the upper end");
  Json nan = base;
  constant(nan, "k_g")["enclosure"][1] = "nan";
  expect_malformed(check(Honest::kCertified, nan), "is not a hexadecimal double");
  Json decimal = base;
  constant(decimal, "k_g")["enclosure"][1] = "20.7";
  expect_malformed(check(Honest::kCertified, decimal), "is not a hexadecimal double");
  const Outcome directory = check_file(folder(Honest::kCertified));
  EXPECT_TRUE(directory.malformed);
  EXPECT_NE(directory.message.find("it is a directory"), std::string::npos) << directory.message;
  std::ofstream(folder(Honest::kCertified) / "c.json") << "{\"format\": \"fbverify-certificate\", \"format_version\": 3, ";
  expect_malformed(check_file(folder(Honest::kCertified) / "c.json"), "not JSON");
}

// ---- one forgery per kind of field --------------------------------------------------------

struct Forgery {
  const char* name;
  Honest base;
  std::function<void(Json&)> edit;
  const char* failure;  // a failure line mentions this (or, for malformed ones, the message)
  bool malformed = false;
};

std::vector<Forgery> forgeries() {
  const auto scale_upper = [](const char* name, double f) {
    return [name, f](Json& c) {
      Json& e = constant(c, name)["enclosure"];
      e[1] = hex(from_hex(e[1]) * f);
    };
  };
  return {
      {"swapped constants", Honest::kNotCertified,
       [](Json& c) { std::swap(constant(c, "k_g")["name"], constant(c, "lambda_max_H")["name"]); }, "the certificate claims"},
      {"removed constant", Honest::kNotCertified, [](Json& c) { c["constants"].erase(1); }, "k_g is missing"},
      {"duplicated constant", Honest::kNotCertified, [](Json& c) { c["constants"].push_back(c["constants"][0]); }, "appears more than once"},
      {"extra constant", Honest::kNotCertified,
       [](Json& c) {
         Json k = constant(c, "k_g");
         k["name"] = "k_C";
         c["constants"].push_back(k);
       },
       "k_C is not a constant the conditions use"},
      {"tighter claimed bound", Honest::kNotCertified, scale_upper("lambda_max_H", 1 - 1e-9), "the certificate claims"},
      {"looser claimed bound (harmless in itself, but not what the proof proves)", Honest::kNotCertified,
       scale_upper("lambda_max_H", 1 + 1e-3), "the certificate claims"},
      {"raised attained side", Honest::kNotCertified,
       [](Json& c) {
         Json& e = constant(c, "k_g")["enclosure"];
         e[0] = hex(from_hex(e[0]) * 1.05);
       },
       "the certificate claims"},
      {"moved witness", Honest::kNotCertified,
       [](Json& c) {
         for (auto& w : constant(c, "k_g")["witness"]) w["value"] = "0x0p+0";
       },
       "the certificate claims"},
      {"reordered witness", Honest::kNotCertified,
       [](Json& c) { std::swap(constant(c, "k_g")["witness"][0], constant(c, "k_g")["witness"][1]); }, "the witness does not name"},
      {"lowered leaf bound", Honest::kNotCertified,
       [](Json& c) {
         Json& b = constant(c, "lambda_max_H")["cover"]["leaf_bounds"];
         for (auto& x : b) x = hex(from_hex(x) * 0.5);
       },
       "recorded leaf bounds differ"},
      {"changed split", Honest::kNotCertified,
       [](Json& c) {
         std::string s = constant(c, "k_g")["cover"]["splits"];
         s[0] = s[0] == 'a' ? 'b' : 'a';
         constant(c, "k_g")["cover"]["splits"] = s;
       },
       "k_g"},
      {"truncated splits", Honest::kNotCertified,
       [](Json& c) {
         std::string s = constant(c, "k_g")["cover"]["splits"];
         constant(c, "k_g")["cover"]["splits"] = s.substr(0, s.size() - 1);
       },
       "the split sequence ends early"},
      {"trailing split", Honest::kNotCertified,
       [](Json& c) { constant(c, "k_g")["cover"]["splits"] = constant(c, "k_g")["cover"]["splits"].get<std::string>() + "."; },
       "splits after the tree is complete"},
      {"flipped cover direction", Honest::kNotCertified, [](Json& c) { constant(c, "k_g")["cover"]["minimizing"] = true; },
       "the cover does not maximise"},
      {"renamed cover coordinate", Honest::kNotCertified, [](Json& c) { constant(c, "k_g")["cover"]["coordinates"][0] = "x"; },
       "the cover's domain is not"},
      {"widened cover domain", Honest::kNotCertified,
       [](Json& c) { constant(c, "k_g")["cover"]["domain"][0][1] = hex(2.0); }, "the cover's domain is not"},
      {"changed domain range", Honest::kNotCertified, [](Json& c) { c["domain"][1]["range"] = {hex(-1.5), hex(1.5)}; },
       "domain is the model's"},
      {"flipped validity", Honest::kNotCertified,
       [](Json& c) { constant(c, "k_x")["valid"] = !constant(c, "k_x")["valid"].get<bool>(); }, "contradicts"},
      {"flipped verdict", Honest::kNotCertified, [](Json& c) { c["verdict"] = "certified"; }, "the certificate claims certified"},
      {"flipped condition", Honest::kNotCertified, [](Json& c) { condition(c, "46")["truth"] = "holds"; },
       "the certificate claims otherwise"},
      {"edited margin", Honest::kNotCertified, [](Json& c) { condition(c, "47")["margin"][1] = hex(1e6); },
       "the certificate claims otherwise"},
      {"removed condition", Honest::kNotCertified, [](Json& c) { c["conditions"].erase(2); }, "the certificate claims otherwise"},
      {"changed alpha, gains file gives one", Honest::kCertified, [](Json& c) { c["alpha"]["value"] = {hex(0.25), hex(0.25)}; },
       "alpha is the gains file's"},
      {"edited transcendental assumption", Honest::kNotCertified,
       [](Json& c) { c["transcendental_assumption"] = "sin is exact"; }, "the transcendental assumption"},
      {"edited scope", Honest::kNotCertified, [](Json& c) { c["scope"] = "everywhere"; }, "the stated scope"},
      {"wrong digest", Honest::kNotCertified,
       [](Json& c) { c["inputs"]["sha256"].begin().value() = std::string(64, 'f'); }, "changed since certification"},
      {"model pointed at another model", Honest::kCertified,
       [](Json& c) {
         c["inputs"]["model"] = "model.yaml";
       },
       "is not among the hashed inputs"},
      {"unknown top-level field", Honest::kNotCertified, [](Json& c) { c["trusted"] = true; }, "unknown field `trusted`", true},
      {"unknown field in a constant", Honest::kNotCertified, [](Json& c) { constant(c, "k_g")["status"] = "gap_reached"; },
       "unknown field `status`", true},
      {"format version", Honest::kNotCertified, [](Json& c) { c["format_version"] = 2; }, "format_version", true},
      {"constant of no known name", Honest::kNotCertified, [](Json& c) { constant(c, "k_g")["name"] = "k_q"; },
       "`k_q` is not a constant fbverify certifies", true},
      {"split letter beyond the cover's dimension", Honest::kNotCertified,
       [](Json& c) { constant(c, "max_skew_K_s")["cover"]["splits"] = "z.."; }, "is neither '.'", true},
  };
}

TEST_P(Tampering, EveryKindOfFieldIsRecomputedOrRefused) {
  int rejected = 0, malformed = 0;
  for (const Forgery& f : forgeries()) {
    SCOPED_TRACE(f.name);
    Json c = honest(f.base);
    f.edit(c);
    const Outcome o = check(f.base, c);
    if (f.malformed) {
      expect_malformed(o, f.failure);
      ++malformed;
    } else {
      expect_rejected(o, f.failure);
      ++rejected;
    }
  }
  std::cout << "[ tampering ] " << rejected << " forgeries rejected, " << malformed << " refused as malformed\n";
  EXPECT_GE(rejected + malformed, 20);
}

// nlohmann keeps the last of two equal keys: a second "verdict" would be read by other tools.
TEST_P(Tampering, DuplicateKeysAreRefused) {
  std::string text = honest(Honest::kCertified).dump(1);
  text.insert(text.find("\"verdict\""), "\"verdict\": \"not_certified\",\n ");
  std::ofstream(folder(Honest::kCertified) / "c.json") << text;
  expect_malformed(check_file(folder(Honest::kCertified) / "c.json"), "appears twice");
}

// The informational field: which fbverify wrote it. A certificate is replayed by the checker it
// is given to, whatever wrote it, so another version string changes nothing the check decides.
TEST_P(Tampering, ToolVersionIsInformationOnly) {
  Json c = honest(Honest::kNotCertified);
  c["tool_version"] = "0.0.0";
  const Outcome o = check(Honest::kNotCertified, c);
  ASSERT_FALSE(o.malformed);
  EXPECT_TRUE(o.report.replays());
}

TEST_P(Tampering, ChangedInputFileFails) {
  const fs::path gains = folder(Honest::kNotCertified) / "gains-paper-pitch-1.4.yaml";
  const std::string original = text_of(gains);
  std::ofstream(gains) << original << "\n# tampered\n";
  expect_rejected(check(Honest::kNotCertified, honest(Honest::kNotCertified)), "changed since certification");
  std::ofstream(gains) << original;
  EXPECT_TRUE(check(Honest::kNotCertified, honest(Honest::kNotCertified)).report.replays());
}

INSTANTIATE_TEST_SUITE_P(ElementaryFunctions, Tampering, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Exact" : "Fast"; });

}  // namespace
}  // namespace fbv
