// Reports through the fbverify binary: bad report names are bad input (exit 3, before any
// search), and `--certify` on the planar model writes the HTML and JUnit reports, which
// `fbverify report` renders again, identically, from the saved result JSON.
#include "cli/run_fbverify.hpp"

namespace fbv::test {
namespace {

const std::filesystem::path kPlanarGains = source_dir() / "models/planar/gains-paper.yaml";

TEST(ReportCli, ReportNamesOtherThanMarkdownOrHtmlAreBadInput) {
  const ScratchDir dir;
  const auto pdf = dir.path() / "x.pdf";
  expect_bad_input(run_fbverify(dir, "--certify " + quoted(kPlanarGains) + " --report " + quoted(pdf)), pdf.string() + ": ",
                   "unknown report format '.pdf'");
  const auto xml = dir.path() / "x.xml";
  expect_bad_input(run_fbverify(dir, "certify " + quoted(kPlanarGains) + " --report " + quoted(xml)), xml.string() + ": ",
                   "use --junit");
  const auto html = dir.path() / "x.html";
  expect_bad_input(run_fbverify(dir, "--certify " + quoted(kPlanarGains) + " --junit " + quoted(html)), html.string() + ": ",
                   "name the file .xml");
  const auto result = dir.write("result.json", "{}");
  expect_bad_input(run_fbverify(dir, "report " + quoted(result) + " --out " + quoted(pdf)), pdf.string() + ": ",
                   "unknown report format");
  expect_bad_input(run_fbverify(dir, "report " + quoted(result) + " --out " + quoted(html)), result.string() + ": ",
                   "not an fbverify certification result");
  EXPECT_FALSE(std::filesystem::exists(html));
}

TEST(ReportCli, CertifyWritesReportsThatRenderAgainFromTheSavedResult) {
  const ScratchDir dir;
  const auto html = dir.path() / "x.html", junit = dir.path() / "x.xml", json = dir.path() / "x.json";
  const auto certify = run_fbverify(dir, "--certify " + quoted(kPlanarGains) + " --time-limit 1 --quiet --report " +
                                            quoted(html) + " --junit " + quoted(junit) + " --json-out " + quoted(json));
  // (48) fails by hundreds on the planar model's full passive domain, whatever the time limit.
  EXPECT_EQ(certify.exit_code, exit_code::kNotCertified) << certify.err;
  const std::string page = read_all(html), xml = read_all(junit);
  EXPECT_NE(page.find("<p class=\"verdict violated\">Not certified: "), std::string::npos);
  EXPECT_NE(page.find("<td>(48)</td>"), std::string::npos);
  EXPECT_NE(page.find("models/planar/planar.urdf"), std::string::npos);  // the inputs' hashes
  EXPECT_NE(xml.find("<testsuite name=\"fbverify.planar_mobile_manipulator\" tests=\"7\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"violated\""), std::string::npos);

  const auto again = dir.path() / "again.xml", md = dir.path() / "again.md";
  const auto report = run_fbverify(dir, "report " + quoted(json) + " --out " + quoted(again) + " --out " + quoted(md));
  EXPECT_EQ(report.exit_code, exit_code::kSuccess) << report.err;
  EXPECT_EQ(read_all(again), xml);
  EXPECT_NE(read_all(md).find("> **Not certified: "), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "again-figure-1.svg"));
}

}  // namespace
}  // namespace fbv::test
