// `fbverify check` as a CI gate runs it: exit 0 only for a certificate that replays with a
// certified verdict; 1 or 2 for honest certificates of gains that do not certify; 5 for one
// that does not replay; 3 for a file that is not a certificate; several files: the worst.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/run_fbverify.hpp"

namespace fbv::test {
namespace {

namespace fs = std::filesystem;

class CheckCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir();
    fs::copy(shipped_model("planar"), dir_->path() / "planar");
    // Table I's gains do not certify: (46) is violated for sure.
    const test::Run r = run_fbverify(*dir_, "--certify " + quoted(dir_->path() / "planar/gains-paper-pitch-1.4.yaml") +
                                          " --time-limit 0 --max-boxes 1000 --quiet --cert " + quoted(not_certified()));
    ASSERT_EQ(r.exit_code, exit_code::kNotCertified) << r.out << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path not_certified() { return dir_->path() / "planar/not-certified.cert.json"; }
  static inline ScratchDir* dir_ = nullptr;
};

TEST_F(CheckCli, AnHonestNotCertifiedCertificateFailsTheGate) {
  const test::Run r = run_fbverify(*dir_, "check " + quoted(not_certified()));
  EXPECT_EQ(r.exit_code, exit_code::kNotCertified) << r.out;
  EXPECT_NE(r.out.find("check: FAILED: the certificate replays, but its verdict is NOT CERTIFIED"), std::string::npos) << r.out;
}

TEST_F(CheckCli, AForgedCertificateIsRejected) {
  std::string text = read_all(not_certified());
  text.replace(text.find("\"verdict\": \"not_certified\""), 26, "\"verdict\": \"certified\"");
  const fs::path forged = dir_->path() / "planar/forged.cert.json";
  std::ofstream(forged) << text;
  const test::Run r = run_fbverify(*dir_, "check " + quoted(forged));
  EXPECT_EQ(r.exit_code, exit_code::kCertificateRejected) << r.out;
  EXPECT_NE(r.out.find("check: REJECTED"), std::string::npos) << r.out;
  // With an honest one, the worst decides: rejected before not certified.
  EXPECT_EQ(run_fbverify(*dir_, "check " + quoted(not_certified()) + " " + quoted(forged)).exit_code, exit_code::kCertificateRejected);
}

TEST_F(CheckCli, NotACertificateIsBadInputNamingTheFile) {
  const fs::path bogus = dir_->path() / "bogus.json";
  std::ofstream(bogus) << "{\"format\": \"fbverify-certificate\", \"format_version\": 3}\n";
  expect_bad_input(run_fbverify(*dir_, "check " + quoted(bogus)), bogus.string(), "missing field");
  expect_bad_input(run_fbverify(*dir_, "check " + quoted(dir_->path())), dir_->path().string(), "it is a directory");
}

TEST_F(CheckCli, ACertificateThatCannotBeWrittenIsBadInput) {
  const test::Run r = run_fbverify(*dir_, "--certify " + quoted(dir_->path() / "planar/gains-paper-pitch-1.4.yaml") +
                                        " --time-limit 0 --max-boxes 50 --quiet --cert /no/such/dir/x.json");
  EXPECT_EQ(r.exit_code, exit_code::kBadInput) << r.out << r.err;
  EXPECT_NE(r.err.find("/no/such/dir/x.json: cannot write here: the folder /no/such/dir does not exist"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fbv::test
