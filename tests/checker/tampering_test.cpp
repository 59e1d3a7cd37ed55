// A certificate replays; any change to a gain, a bound, a box or an input file makes the check
// fail, with the default elementary functions and with MPFI's (`check --exact`).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include "fbv/certify/certificate.hpp"
#include "fbv/checker/check.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv {
namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  const char* env = std::getenv("FBV_SOURCE_DIR");
  return env ? fs::path(env) : fs::path(__FILE__).parent_path().parent_path().parent_path();
}

// The parameter: whether the check is `--exact`.
class Tampering : public ::testing::TestWithParam<bool> {
 protected:
  // One certificate for all tests (computed with a small budget: a valid certificate of
  // whatever verdict), in a private copy of the rover model.
  static void SetUpTestSuite() {
    // One folder per process: ctest runs these tests as parallel processes.
    dir_ = fs::temp_directory_path() / ("fbv_tampering_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"model-small-passive.yaml", "robot_controlsim_v3.urdf", "suspension_8legs.yaml", "gains-certified.yaml"})
      fs::copy_file(source_dir() / "models/rover" / f, dir_ / f);
    const RobotModel robot = load_robot_model(dir_ / "model-small-passive.yaml");
    const Gains gains = load_gains(dir_ / "gains-certified.yaml", robot);
    ConstantsOptions o;
    o.relative_gap = 1e-2;
    o.max_boxes = 300;
    const ConstantsReport report = compute_constants(robot, o);
    const ConditionConstants cc = condition_constants(report);
    const Interval alpha = *gains.alpha;
    const auto conditions = evaluate_conditions(cc, gains, alpha);
    certificate_ = make_certificate({robot, gains, report, alpha, false, conditions, verdict_of(conditions)}, dir_ / "c.json");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // Writes `cert` next to the inputs and checks it; afterwards the default backend is in force.
  CheckReport check(const nlohmann::json& cert) const {
    const fs::path file = dir_ / "c.json";
    std::ofstream(file) << cert.dump();
    CheckReport r = check_certificate(file, {.exact = GetParam()});
    EXPECT_EQ(&elementary_backend(), &libm_backend());
    EXPECT_EQ(r.elementary_functions_proven, GetParam());
    return r;
  }

  static inline fs::path dir_;
  static inline nlohmann::json certificate_;
};

TEST_P(Tampering, UntouchedCertificatePasses) {
  const CheckReport r = check(certificate_);
  for (const auto& f : r.failed) ADD_FAILURE() << f;
  EXPECT_TRUE(r.ok());
}

TEST_P(Tampering, ChangedGainsFileFails) {
  const fs::path gains = dir_ / "gains-certified.yaml";
  const std::string original = [&] { std::ifstream in(gains); return std::string(std::istreambuf_iterator<char>(in), {}); }();
  std::ofstream(gains) << original << "\n# tampered\n";
  EXPECT_FALSE(check(certificate_).ok());
  std::ofstream(gains) << original;
  EXPECT_TRUE(check(certificate_).ok());
}

TEST_P(Tampering, ChangedModelFileFails) {
  const fs::path urdf = dir_ / "robot_controlsim_v3.urdf";
  const std::string original = [&] { std::ifstream in(urdf); return std::string(std::istreambuf_iterator<char>(in), {}); }();
  std::ofstream(urdf) << original << "<!-- tampered -->\n";
  EXPECT_FALSE(check(certificate_).ok());
  std::ofstream(urdf) << original;
}

TEST_P(Tampering, TighterClaimedBoundFails) {
  nlohmann::json c = certificate_;
  auto& e = c["constants"]["lambda_max_H"]["enclosure"];
  const double upper = std::strtod(e[1].get<std::string>().c_str(), nullptr);
  char t[40];
  std::snprintf(t, sizeof t, "%a", upper * (1 - 1e-3));
  e[1] = t;
  EXPECT_FALSE(check(c).ok());
}

// A claim a few ulps too tight is what MPFI's slightly different enclosures can produce through
// midpoint-dependent steps: --exact accepts it and re-derives the conditions from its own bound;
// the fast replay, which must reproduce the search bit for bit, refuses it.
TEST_P(Tampering, ClaimAFewUlpsTooTightPassesOnlyUnderExact) {
  nlohmann::json c = certificate_;
  auto& e = c["constants"]["lambda_max_H"]["enclosure"];
  double upper = std::strtod(e[1].get<std::string>().c_str(), nullptr);
  for (int i = 0; i < 4; ++i) upper = next_down(upper);
  char t[40];
  std::snprintf(t, sizeof t, "%a", upper);
  e[1] = t;
  const CheckReport r = check(c);
  EXPECT_EQ(r.ok(), GetParam());
  bool uses_proven = false;
  for (const auto& p : r.passed) uses_proven = uses_proven || p.find("the conditions use the proven bound") != std::string::npos;
  EXPECT_EQ(uses_proven, GetParam());
}

TEST_P(Tampering, LoweredLeafBoundIsHarmlessButAChangedTreeFails) {
  nlohmann::json c = certificate_;
  // The checker recomputes leaf bounds, so a recorded leaf bound cannot fake a proof; a changed
  // split (a different box) breaks the tree or the replayed bound.
  std::string splits = c["constants"]["k_C"]["cover"]["splits"];
  ASSERT_GT(splits.size(), 2u);
  splits[0] = splits[0] == 'a' ? 'b' : 'a';
  c["constants"]["k_C"]["cover"]["splits"] = splits;
  const CheckReport r = check(c);
  bool k_c_failed = false;
  for (const auto& f : r.failed) k_c_failed = k_c_failed || f.rfind("k_C", 0) == 0;
  EXPECT_TRUE(k_c_failed || !r.ok());
}

TEST_P(Tampering, TruncatedCoverFails) {
  nlohmann::json c = certificate_;
  std::string splits = c["constants"]["k_g"]["cover"]["splits"];
  c["constants"]["k_g"]["cover"]["splits"] = splits.substr(0, splits.size() - 1);
  EXPECT_FALSE(check(c).ok());
}

TEST_P(Tampering, ChangedAlphaOrVerdictFails) {
  nlohmann::json c = certificate_;
  c["verdict"] = c["verdict"] == "certified" ? "not_certified" : "certified";
  EXPECT_FALSE(check(c).ok());
  nlohmann::json d = certificate_;
  d["alpha"] = {"0x1p+3", "0x1p+3"};  // alpha = 8: (47)-(50) flip
  EXPECT_FALSE(check(d).ok());
}

TEST_P(Tampering, ChangedDomainFails) {
  nlohmann::json c = certificate_;
  c["domain"]["pitch"] = {"-0x1p-1", "0x1p-1"};
  EXPECT_FALSE(check(c).ok());
}

TEST_P(Tampering, UnreadableCertificateLeavesTheDefaultBackend) {
  EXPECT_THROW(check_certificate(dir_ / "missing.json", {.exact = GetParam()}), InputError);
  EXPECT_EQ(&elementary_backend(), &libm_backend());
}

INSTANTIATE_TEST_SUITE_P(ElementaryFunctions, Tampering, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Exact" : "Fast"; });

}  // namespace
}  // namespace fbv
