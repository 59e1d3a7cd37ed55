// `--constants CERT`: reuse_certified_constants takes from a certificate only its covers and
// witnesses, recomputes every bound on the model at hand, and reuses a constant only where the
// replay agrees with the file bit for bit and the certificate is of that model. A certificate
// made from reused constants replays like one made by searching.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "fbv/conditions/certificate.hpp"
#include "fbv/certify/sweep.hpp"
#include "fbv/checker/check.hpp"
#include "fbv/io/input_error.hpp"
#include "model/test_models.hpp"

namespace fbv {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::vector<std::string> names_of(const std::vector<CertifiedConstant>& constants) {
  std::vector<std::string> names;
  for (const auto& c : constants) names.push_back(c.name());
  return names;
}

class Reuse : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("fbv_reuse_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::copy(test::shipped_model("planar"), dir_);
    robot_ = new RobotModel(load_robot_model(dir_ / "model-pitch-1.4.yaml"));
    const Gains gains = load_gains(dir_ / "gains-paper-tuned.yaml", *robot_);
    ConstantsOptions o;
    o.max_boxes = 3000;  // every constant proven: the gains certify
    searched_ = new GainsVerdict(certify_gains(*robot_, gains, o));
    const GainsVerdict& v = *searched_;
    CertificateFile::write(make_certificate({*robot_, gains, v.report, v.alpha_enclosure, v.alpha_chosen, v.conditions, v.verdict},
                                            dir_ / "c.json"),
                           dir_ / "c.json");
  }
  static void TearDownTestSuite() {
    delete robot_;
    delete searched_;
    fs::remove_all(dir_);
  }

  static fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static Json certificate() {
    std::ifstream in(dir_ / "c.json");
    return Json::parse(in);
  }

  static inline fs::path dir_;
  static inline RobotModel* robot_ = nullptr;
  static inline GainsVerdict* searched_ = nullptr;
};

TEST_F(Reuse, ACertificateOfTheSameModelGivesBackEveryConstantItProves) {
  ASSERT_EQ(searched_->verdict, Verdict::kCertified);  // so that every constant is proven (k_x too)
  const ReusedConstants r = reuse_certified_constants(dir_ / "c.json", *robot_);
  EXPECT_EQ(names_of(r.constants).size(), constants_the_conditions_use().size());
  EXPECT_EQ(r.constants.front().id, ConstantId::kKx);  // the minima over its ball come after it
  for (const auto& c : r.constants) {
    const CertifiedConstant& s = searched_->report.get(c.id);
    EXPECT_EQ(c.lower, s.lower) << c.name();
    EXPECT_EQ(c.upper, s.upper) << c.name();
    EXPECT_EQ(c.cover.splits, s.cover.splits) << c.name();
  }
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("reused"), std::string::npos) << r.notes[0];
}

TEST_F(Reuse, ReusedConstantsGiveTheSameVerdictAndACertificateThatCheckReplays) {
  const Gains gains = load_gains(dir_ / "gains-paper-pitch-1.4.yaml", *robot_);  // other gains, same model
  ConstantsOptions o;
  o.max_boxes = 1;  // a search with this budget proves nothing: every constant must come from the certificate
  const GainsVerdict v = certify_gains(*robot_, gains, o, reuse_certified_constants(dir_ / "c.json", *robot_).constants);
  for (const auto& name : constants_the_conditions_use()) EXPECT_EQ(v.report.get(name).upper, searched_->report.get(name).upper);
  const fs::path file = dir_ / "from-reused.json";
  CertificateFile::write(make_certificate({*robot_, gains, v.report, v.alpha_enclosure, v.alpha_chosen, v.conditions, v.verdict}, file),
                         file);
  const CheckReport check = check_certificate(file);
  EXPECT_TRUE(check.replays()) << (check.failed.empty() ? "" : check.failed.front());
  EXPECT_EQ(check.verdict, v.verdict);
}

TEST_F(Reuse, AClaimTheReplayContradictsIsNotReused) {
  Json cert = certificate();
  for (auto& c : cert["constants"])
    if (c["name"] == "k_g") {
      char lowered[40];
      const CertifiedConstant& k_g = searched_->report.get(ConstantId::kKg);
      std::snprintf(lowered, sizeof lowered, "%a", 0.5 * (k_g.lower + k_g.upper));
      c["enclosure"][1] = lowered;
    }
  const ReusedConstants r = reuse_certified_constants(write("forged.json", cert.dump(1)), *robot_);
  const auto names = names_of(r.constants);
  EXPECT_EQ(std::count(names.begin(), names.end(), "k_g"), 0);
  EXPECT_EQ(names.size(), constants_the_conditions_use().size() - 1);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_NE(r.notes[1].find("searched k_g"), std::string::npos) << r.notes[1];
}

TEST_F(Reuse, ACertificateOfAnotherModelReusesNothing) {
  const RobotModel other = load_robot_model(dir_ / "model.yaml");
  const ReusedConstants r = reuse_certified_constants(dir_ / "c.json", other);
  EXPECT_TRUE(r.constants.empty());
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("another model"), std::string::npos) << r.notes[0];
}

TEST_F(Reuse, TheJsonOfConstantsHasNoProofToReuse) {
  const ReusedConstants r = reuse_certified_constants(write("constants.json", R"({"model": "planar", "constants": {}})"), *robot_);
  EXPECT_TRUE(r.constants.empty());
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("no covers"), std::string::npos) << r.notes[0];
}

TEST_F(Reuse, AnyOtherFileIsBadInputNamingIt) {
  const fs::path file = write("other.json", "[1, 2]");
  try {
    reuse_certified_constants(file, *robot_);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fbv
