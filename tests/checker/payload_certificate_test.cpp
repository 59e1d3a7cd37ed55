// A certificate over a payload range: it replays, each rigid-body witness names an admissible
// payload candidate at which its value is attained (the double model there reproduces it, as
// `fbverify eval --payload candidate=N` does), and changing the candidate makes the check fail.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "fbv/conditions/certificate.hpp"
#include "fbv/checker/check.hpp"
#include "fbv/constants/constants.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {
namespace {

namespace fs = std::filesystem;

fs::path source_dir() {
  const char* env = std::getenv("FBV_SOURCE_DIR");
  return env ? fs::path(env) : fs::path(__FILE__).parent_path().parent_path().parent_path();
}

class PayloadCertificate : public ::testing::Test {
 protected:
  // The planar model with a payload of 0 to 3 kg at link B (the arm's tip), a tiny budget.
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("fbv_payload_certificate_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"planar.urdf", "gains-paper.yaml"}) fs::copy_file(source_dir() / "models/planar" / f, dir_ / f);
    std::ifstream in(source_dir() / "models/planar/model.yaml");
    std::ofstream(dir_ / "model.yaml") << in.rdbuf()
                                       << "payload:\n  link: B\n  mass: [0, 3]\n  com: [[0.2, 0.3], [-0.02, 0.02], 0]\n"
                                          "  inertia: {radius: 0.05}\n";
    robot_ = load_robot_model(dir_ / "model.yaml");
    const Gains gains = load_gains(dir_ / "gains-paper.yaml", robot_);
    ConstantsOptions o;
    o.relative_gap = 1e-2;
    o.max_boxes = 200;
    report_ = compute_constants(robot_, o);
    const auto conditions = evaluate_conditions(condition_constants(report_), gains, *gains.alpha);
    certificate_ = nlohmann::json::parse(CertificateFile::to_text(
        make_certificate({robot_, gains, report_, *gains.alpha, false, conditions, verdict_of(conditions)}, dir_ / "c.json")));
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static CheckReport check(const nlohmann::json& cert) {
    std::ofstream(dir_ / "c.json") << cert.dump();
    return check_certificate(dir_ / "c.json");
  }

  static inline fs::path dir_;
  static inline RobotModel robot_;
  static inline ConstantsReport report_;
  static inline nlohmann::json certificate_;
};

TEST_F(PayloadCertificate, Replays) {
  const CheckReport r = check(certificate_);
  for (const auto& f : r.failed) ADD_FAILURE() << f;
  EXPECT_TRUE(r.replays());
}

// lambda_max_H is attained at the recorded payload: the double model there, at the witness
// state, is at least the claimed lower side (up to its rounding).
TEST_F(PayloadCertificate, WitnessIsAttainedAtTheRecordedPayload) {
  const CertifiedConstant& c = report_.get(ConstantId::kLambdaMaxH);
  const auto index = recorded_candidate(c.witness);
  ASSERT_TRUE(index);
  const auto candidates = payload_candidates(*robot_.payload);
  ASSERT_LT(*index, static_cast<int>(candidates.size()));
  const RobotModel at = at_payload(robot_, candidates[*index]);
  VectorX<double> x(robot_.nq());
  for (int i = 0; i < robot_.nq(); ++i)
    for (const auto& [name, v] : c.witness)
      if (name == robot_.coordinates[i].name) x[i] = v;
  const Eigen::MatrixXd h = mass_matrix_of<double>(at.rigid.cast<double>(), x);
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues().maxCoeff();
  EXPECT_GE(largest, c.lower * (1 - 1e-12));
  EXPECT_LE(largest, c.upper * (1 + 1e-12));
  // The heaviest payload gives the largest H eigenvalue here: the witness is not at 0 kg.
  EXPECT_GT(candidates[*index].mass.lower(), 0.0);
}

TEST_F(PayloadCertificate, ChangedCandidateFails) {
  nlohmann::json c = certificate_;
  nlohmann::json* w = nullptr;
  for (auto& k : c["constants"])
    if (k["name"] == "lambda_max_H") w = &k["witness"];
  ASSERT_TRUE(w);
  bool found = false;
  for (auto& entry : *w)
    if (entry["name"] == "payload.candidate") {
      found = true;
      entry["value"] = entry["value"] == "0x0p+0" ? "0x1p+0" : "0x0p+0";
    }
  ASSERT_TRUE(found);
  EXPECT_FALSE(check(c).replays());
}

}  // namespace
}  // namespace fbv
