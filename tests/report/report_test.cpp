// Reports rendered from hand-written result JSON: the verdict sentence of each verdict, one row
// per condition, escaping of input text, no URL in the HTML, JUnit counts and elements (parsed
// with TinyXML), the margin chart's bars, and reading results back (infinities, old results,
// malformed ones).
#include <gtest/gtest.h>
#include <tinyxml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>

#include "fbv/io/input_error.hpp"
#include "fbv/report/report.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

using report::Result;
constexpr double kInf = std::numeric_limits<double>::infinity();

const std::array<const char*, 6> kIds = {"45", "46", "47", "48", "49", "50"};

nlohmann::json condition(const std::string& id, Truth truth, bool decides = true) {
  nlohmann::json c;
  c["id"] = id;
  c["statement"] = "lambda_min(K_" + id + ") > alpha lambda_max(H)";
  c["truth"] = to_string(truth);
  c["decides"] = decides;
  c["threshold"] = {4.0, 5.0};
  switch (truth) {
    case Truth::kHolds: c["value"] = {10.0, 10.5}, c["margin"] = {5.0, 6.5}; break;
    case Truth::kViolated: c["value"] = {1.0, 1.0}, c["margin"] = {-4.0, -3.0}; break;
    case Truth::kUndecided: c["value"] = {4.5, 4.6}, c["margin"] = {-0.5, 0.6}; break;
  }
  if (truth != Truth::kHolds) c["advice"] = "raise K_" + id;
  c["uses"] = id == "45" ? std::vector<std::string>{} : std::vector<std::string>{"lambda_max_H", "k_g", "k_x"};
  return c;
}

nlohmann::json constant(double lower, double upper, const char* status) {
  return {{"lower", lower}, {"upper", upper}, {"sense", "supremum"}, {"status", status}, {"witness", {{"q_A", 0.5}}}};
}

// Conditions (45)-(50) with these truths, the informational (46-printed), and the verdict they give.
nlohmann::json result_json(const std::array<Truth, 6>& truths) {
  nlohmann::json j;
  bool violated = false, undecided = false;
  j["conditions"] = nlohmann::json::array();
  for (std::size_t i = 0; i < kIds.size(); ++i) {
    j["conditions"].push_back(condition(kIds[i], truths[i]));
    if (i == 1) j["conditions"].push_back(condition("46-printed", Truth::kViolated, false));
    violated = violated || truths[i] == Truth::kViolated;
    undecided = undecided || truths[i] == Truth::kUndecided;
  }
  j["verdict"] = violated ? "not_certified" : undecided ? "inconclusive" : "certified";
  j["alpha"] = 0.8;
  j["alpha_chosen_by_fbverify"] = false;
  j["model"] = "planar";
  j["model_file"] = "models/planar/model.yaml";
  j["gains_file"] = "models/planar/gains.yaml";
  j["tool_version"] = "0.1.0";
  j["search"] = {{"relative_gap", 1e-3}, {"time_limit_seconds", 1.0}};
  j["constants"]["lambda_max_H"] = constant(58.5, 58.8, "budget_exhausted");
  j["constants"]["k_g"] = constant(76.9, 138.2, "budget_exhausted");
  j["constants"]["k_x"] = constant(1.5708, 1.5709, "gap_reached");
  j["constants"]["k_C"] = constant(7.8, 100.0, "budget_exhausted");  // looser, but no condition uses it
  j["domain"] = {{"q_A", {-3.14, 3.14}}, {"y_r", {-0.5, 0.5}}};
  j["lint"] = nlohmann::json::array();
  j["inputs"]["sha256"]["models/planar/gains.yaml"] = "ab12";
  return j;
}

Result result_of(const std::array<Truth, 6>& truths) { return report::ResultFile::from_json(result_json(truths), "test"); }

constexpr auto H = Truth::kHolds, V = Truth::kViolated, U = Truth::kUndecided;

std::string html_of(const Result& r, const std::vector<report::Figure>& figures = {}) {
  return report::html_report(report::report_document(r, figures));
}
std::string markdown_of(const Result& r) { return report::markdown_report(report::report_document(r), "r"); }

TEST(Report, VerdictSentenceSaysWhatTheVerdictMeans) {
  const Result certified = result_of({H, H, H, H, H, H});
  const std::string sentence = report::verdict_sentence(certified);
  EXPECT_EQ(sentence.rfind("Certified: with alpha = 0.8", 0), 0u) << sentence;
  EXPECT_NE(sentence.find("on the declared domain"), std::string::npos);

  const std::string not_certified = report::verdict_sentence(result_of({H, V, H, V, U, H}));
  EXPECT_EQ(not_certified.rfind("Not certified: (46) and (48) are violated for sure", 0), 0u) << not_certified;
  EXPECT_NE(not_certified.find("does not prove the closed loop unstable"), std::string::npos);

  // k_g has the largest gap of the constants (46) uses; k_C is looser but (46) does not use it.
  const std::string inconclusive = report::verdict_sentence(result_of({H, U, H, H, H, H}));
  EXPECT_EQ(inconclusive.rfind("Inconclusive: (46) is undecided", 0), 0u) << inconclusive;
  EXPECT_NE(inconclusive.find("tighten k_g (relative gap 44.4%, time budget exhausted)"), std::string::npos) << inconclusive;
  EXPECT_EQ(inconclusive.find("k_C"), std::string::npos) << inconclusive;
  EXPECT_NE(inconclusive.find("a larger --time-limit (this run: 1 s)"), std::string::npos) << inconclusive;

  nlohmann::json unproven = result_json({H, H, H, U, H, H});
  unproven["constants"]["k_x"]["status"] = "not_proven";
  const std::string unproven_sentence = report::verdict_sentence(report::ResultFile::from_json(unproven, "test"));
  EXPECT_NE(unproven_sentence.find("k_x is not proven"), std::string::npos) << unproven_sentence;
  EXPECT_NE(unproven_sentence.find("; tighten k_g"), std::string::npos) << unproven_sentence;  // the other bounds still count

  // The sentence comes first in both documents, coloured by the verdict in HTML.
  for (const auto& [r, tone] : {std::pair{certified, "holds"}, {result_of({V, H, H, H, H, H}), "violated"},
                                {result_of({U, H, H, H, H, H}), "undecided"}}) {
    const std::string md = markdown_of(r), html = html_of(r);
    EXPECT_EQ(md.find("\n\n> **"), md.find('\n')) << md;
    EXPECT_LT(md.find(report::verdict_sentence(r).substr(0, 12)), md.find("## Conditions"));
    EXPECT_NE(html.find(std::string("<p class=\"verdict ") + tone + "\">" + report::verdict_sentence(r).substr(0, 12)),
              std::string::npos);
    EXPECT_LT(html.find("class=\"verdict"), html.find("<table>"));
  }
}

TEST(Report, EveryConditionHasARowWithItsVerdict) {
  const Result r = result_of({H, V, U, H, V, U});
  const std::string md = markdown_of(r), html = html_of(r);
  for (const auto& c : r.conditions) {
    const std::string label = report::truth_label(c);
    const auto md_row = md.find("\n| (" + c.id + ") |");
    ASSERT_NE(md_row, std::string::npos) << c.id;
    const std::string md_line = md.substr(md_row + 1, md.find('\n', md_row + 1) - md_row - 1);
    EXPECT_NE(md_line.find("| lambda\\_min(K\\_" + c.id + ") \\> alpha lambda\\_max(H) | " + label + " | "), std::string::npos)
        << md_line;
    std::string margin = report::format_bounds(c.margin);  // as Markdown writes it: brackets escaped
    for (std::size_t at = margin.find_first_of("[]"); at != std::string::npos; at = margin.find_first_of("[]", at + 2))
      margin.insert(at, "\\");
    EXPECT_NE(md_line.find(" | " + margin + " | "), std::string::npos) << md_line;

    const auto html_row = html.find("<td>(" + c.id + ")</td>");
    ASSERT_NE(html_row, std::string::npos) << c.id;
    const std::string tr = html.substr(html.rfind("<tr", html_row), html.find("</tr>", html_row) - html.rfind("<tr", html_row));
    EXPECT_NE(tr.find("<td>lambda_min(K_" + c.id + ") &gt; alpha lambda_max(H)</td><td>" + label + "</td>"), std::string::npos)
        << tr;
    EXPECT_NE(tr.find("class=\"" + std::string(c.decides ? to_string(c.truth) : "info") + "\""), std::string::npos) << tr;
    if (c.decides && c.truth == Truth::kViolated) { EXPECT_NE(tr.find("raise K_" + c.id), std::string::npos) << tr; }
    if (c.decides && c.truth == Truth::kUndecided) { EXPECT_NE(tr.find("tighten k_g"), std::string::npos) << tr; }
  }
  // Every Markdown table (a block of | lines): a header, its rule, rows with as many cells
  // (unescaped |) as the header.
  const auto cells = [](const std::string& line) {
    int bars = 0;
    for (std::size_t i = 0; i < line.size(); ++i) bars += line[i] == '|' && (i == 0 || line[i - 1] != '\\');
    return bars - 1;
  };
  int tables = 0;
  for (std::size_t at = md.find("\n\n|"); at != std::string::npos; at = md.find("\n\n|", at + 1), ++tables) {
    std::istringstream block(md.substr(at + 2, md.find("\n\n", at + 2) - at - 2));
    std::vector<std::string> lines;
    for (std::string line; std::getline(block, line);) lines.push_back(line);
    ASSERT_GE(lines.size(), 2u);
    std::string rule = "|";
    for (int i = 0; i < cells(lines[0]); ++i) rule += "---|";
    EXPECT_EQ(lines[1], rule);
    for (const auto& line : lines) EXPECT_EQ(cells(line), cells(lines[0])) << line;
  }
  EXPECT_EQ(tables, 4);  // conditions, constants, domain, inputs

  // The sections, in the order a reader needs them.
  std::size_t last = 0;
  for (const char* title : {"Conditions", "Constants", "Lint findings", "Figures", "Domain", "Assumptions", "Inputs"}) {
    const auto at = html.find(std::string("<h2>") + title);
    ASSERT_NE(at, std::string::npos) << title;
    EXPECT_GT(at, last) << title;
    last = at;
  }
  EXPECT_NE(html.find("<td>k_g</td><td>supremum</td><td>[76.9, 138.2]</td><td>44.4%</td><td>budget_exhausted</td><td>q_A = 0.5</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>y_r</td><td>[-0.5, 0.5]</td>"), std::string::npos);
  EXPECT_NE(html.find(report::escape_xml(kTranscendentalAssumption)), std::string::npos);
  EXPECT_NE(html.find("symmetric part"), std::string::npos);
  EXPECT_NE(html.find("declared domain"), std::string::npos);
}

TEST(Report, EscapesTextFromInputFiles) {
  nlohmann::json j = result_json({H, V, H, H, H, H});
  j["lint"].push_back({{"file", "gains<1>.yaml"}, {"line", 7}, {"severity", "warning"}, {"message", "odd <&\"> here\x01"}});
  j["conditions"][0]["statement"] = "<script>alert('x')</script> | *not bold*";
  j["model"] = "arm<b>";
  const Result r = report::ResultFile::from_json(j, "test");

  const std::string html = html_of(r);
  EXPECT_NE(html.find("<li>gains&lt;1&gt;.yaml:7: warning: odd &lt;&amp;&quot;&gt; here</li>"), std::string::npos);
  for (const char* raw : {"<&\">", "<script", "arm<b>", "\x01"}) EXPECT_EQ(html.find(raw), std::string::npos) << raw;
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"), std::string::npos);

  const std::string junit = report::junit_report(r);
  EXPECT_NE(junit.find("odd &lt;&amp;&quot;&gt; here"), std::string::npos);
  for (const char* raw : {"<&\">", "<script", "arm<b>", "\x01"}) EXPECT_EQ(junit.find(raw), std::string::npos) << raw;
  TiXmlDocument xml;
  xml.Parse(junit.c_str());
  EXPECT_FALSE(xml.Error()) << xml.ErrorDesc();

  const std::string md = markdown_of(r);
  EXPECT_NE(md.find("odd \\<\\&\"\\> here"), std::string::npos) << md;
  EXPECT_NE(md.find("| \\<script\\>alert('x')\\</script\\> \\| \\*not bold\\* |"), std::string::npos) << md;
  for (std::size_t at = md.find_first_of("<>&"); at != std::string::npos; at = md.find_first_of("<>&", at + 1))
    if (md.compare(at - 1, 2, "\n>") != 0) {  // not the quote
      EXPECT_EQ(md[at - 1], '\\') << md.substr(at - 10, 20);
    }
}

TEST(Report, HtmlIsOneFileWithoutNetworkReferences) {
  const report::Figure tune{"lambda_min(K_D) bound <vs> alpha",
                            R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" )"
                            R"(width="10" height="10"><circle id="tune-marker" r="3"/></svg>)"};
  const std::string html = html_of(result_of({H, U, V, H, H, H}), {tune});
  EXPECT_NE(html.find(R"(<circle id="tune-marker" r="3"/>)"), std::string::npos);
  EXPECT_NE(html.find("<figcaption>lambda_min(K_D) bound &lt;vs&gt; alpha</figcaption>"), std::string::npos);
  EXPECT_NE(html.find("<figcaption>Relative margin of each deciding condition</figcaption>"), std::string::npos);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  const std::regex network(R"((https?:|//[a-z]|\b(src|href)\s*=|url\(|@import|<script|<link|<iframe|<object))",
                           std::regex::icase);
  std::smatch m;
  EXPECT_FALSE(std::regex_search(html, m, network)) << "found '" << m.str() << "'";
}

// Every combination of truths of (45)-(50): the suite's counts equal its elements, and each
// condition's test case carries the element of its truth.
TEST(Report, JunitHasOneTestCasePerConditionAndCorrectCounts) {
  std::array<Truth, 6> truths{};
  for (int code = 0; code < 729; ++code) {
    int failures = 0, errors = 0;
    for (int i = 0, c = code; i < 6; ++i, c /= 3) {
      truths[i] = std::array{H, V, U}[c % 3];
      failures += truths[i] == V;
      errors += truths[i] == U;
    }
    const Result r = result_of(truths);
    TiXmlDocument xml;
    xml.Parse(report::junit_report(r).c_str());
    ASSERT_FALSE(xml.Error()) << xml.ErrorDesc();
    const TiXmlElement* suites = xml.RootElement();
    ASSERT_STREQ(suites->Value(), "testsuites");
    const TiXmlElement* suite = suites->FirstChildElement("testsuite");
    ASSERT_NE(suite, nullptr);
    EXPECT_STREQ(suite->Attribute("name"), "fbverify.planar");
    for (const TiXmlElement* e : {suites, suite}) {
      EXPECT_EQ(std::stoi(e->Attribute("tests")), 7);
      EXPECT_EQ(std::stoi(e->Attribute("failures")), failures);
      EXPECT_EQ(std::stoi(e->Attribute("errors")), errors);
      EXPECT_EQ(std::stoi(e->Attribute("skipped")), 1);  // (46-printed)
    }
    std::size_t i = 0;
    for (const TiXmlElement* t = suite->FirstChildElement("testcase"); t; t = t->NextSiblingElement("testcase"), ++i) {
      ASSERT_LT(i, r.conditions.size());
      const auto& c = r.conditions[i];
      EXPECT_STREQ(t->Attribute("classname"), "fbverify.planar");
      EXPECT_EQ(std::string(t->Attribute("name")), "(" + c.id + ") " + c.statement);
      const TiXmlElement* child = t->FirstChildElement();
      const char* expected = !c.decides ? "skipped" : c.truth == V ? "failure" : c.truth == U ? "error" : nullptr;
      if (!expected) {
        EXPECT_EQ(child, nullptr) << c.id;
      } else {
        ASSERT_NE(child, nullptr) << c.id;
        EXPECT_STREQ(child->Value(), expected) << c.id;
        EXPECT_EQ(child->NextSiblingElement(), nullptr);
      }
    }
    EXPECT_EQ(i, r.conditions.size());
    const TiXmlElement* properties = suite->FirstChildElement("properties");
    ASSERT_NE(properties, nullptr);
    EXPECT_STREQ(properties->FirstChildElement("property")->Attribute("value"), to_string(r.verdict));
  }
}

TEST(Report, MarginChartHasAColouredBarPerDecidingCondition) {
  const Result r = result_of({H, V, U, H, V, U});
  const report::Figure chart = report::margin_chart(r);
  TiXmlDocument svg;
  svg.Parse(chart.svg.c_str());
  ASSERT_FALSE(svg.Error()) << svg.ErrorDesc();
  const TiXmlElement* zero_line = svg.RootElement()->FirstChildElement("line");
  ASSERT_NE(zero_line, nullptr);
  const double zero = std::stod(zero_line->Attribute("x1"));
  std::vector<const report::ConditionRow*> deciding;
  for (const auto& c : r.conditions)
    if (c.decides) deciding.push_back(&c);
  std::size_t i = 0;
  for (const TiXmlElement* bar = svg.RootElement()->FirstChildElement("rect"); bar; bar = bar->NextSiblingElement("rect"), ++i) {
    ASSERT_LT(i, deciding.size());
    const Truth t = deciding[i]->truth;
    EXPECT_STREQ(bar->Attribute("fill"), t == H ? "#2e7d32" : t == V ? "#c62828" : "#9e9e9e");
    const double x = std::stod(bar->Attribute("x")), right = x + std::stod(bar->Attribute("width"));
    if (t == H) { EXPECT_DOUBLE_EQ(x, zero); }
    if (t == V) { EXPECT_DOUBLE_EQ(right, zero); }
    if (t == U) { EXPECT_TRUE(x < zero && zero < right); }
  }
  EXPECT_EQ(i, deciding.size());
}

// The relative margin keeps the sign that decided the condition, whatever the enclosures.
TEST(Report, RelativeMarginHasTheSignOfTheVerdict) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int n = 0; n < 20000; ++n) {
    report::ConditionRow c;
    const double v0 = u(rng), t0 = u(rng);
    c.value = {v0, v0 + std::fabs(u(rng)) * (n % 3 == 0)};
    c.threshold = {t0, n % 7 == 0 ? kInf : t0 + std::fabs(u(rng))};
    c.margin = {c.value.lower - c.threshold.upper, c.value.upper - c.threshold.lower};
    c.truth = c.margin.lower > 0 ? H : c.margin.upper <= 0 ? V : U;
    const report::Bounds m = report::relative_margin(c);
    ASSERT_LE(m.lower, m.upper);
    ASSERT_TRUE(-1 <= m.lower && m.upper <= 1);
    if (c.truth == H) { ASSERT_GT(m.lower, 0); }
    if (c.truth == V) { ASSERT_LE(m.upper, 0); }
    if (c.truth == U) { ASSERT_TRUE(m.lower <= 0 && 0 <= m.upper); }
  }
}

TEST(Report, ReadsNullAsAnUnboundedSideAndOldResults) {
  nlohmann::json j;
  j["verdict"] = "inconclusive";
  j["alpha"] = 0.5;
  nlohmann::json c = condition("49", U);
  c["threshold"] = {nullptr, nullptr};
  c["margin"] = {nullptr, 1.0};
  c.erase("uses");
  j["conditions"] = {c};
  const Result r = report::ResultFile::from_json(j, "old.json");  // no constants, domain, lint, ... : still a result
  EXPECT_EQ(r.conditions[0].threshold.lower, -kInf);
  EXPECT_EQ(r.conditions[0].threshold.upper, kInf);
  EXPECT_EQ(report::format_bounds(r.conditions[0].margin), "[-∞, 1]");
  const std::string html = html_of(r);
  EXPECT_NE(html.find("Inconclusive: (49) is undecided"), std::string::npos);
  EXPECT_NE(html.find("glibc"), std::string::npos);  // the assumptions, even when the result predates them
}

TEST(Report, RejectsWhatIsNotAResultOrAReportName) {
  nlohmann::json j = result_json({H, H, H, H, H, H});
  for (const char* key : {"verdict", "alpha", "conditions"}) {
    nlohmann::json broken = j;
    broken.erase(key);
    EXPECT_THROW(report::ResultFile::from_json(broken, "x.json"), InputError) << key;
  }
  j["conditions"][2]["truth"] = "maybe";
  EXPECT_THROW(report::ResultFile::from_json(j, "x.json"), InputError);
  j["conditions"][2]["truth"] = "holds";
  j["conditions"][2]["margin"] = {1.0};
  EXPECT_THROW(report::ResultFile::from_json(j, "x.json"), InputError);

  EXPECT_EQ(report::format_of("a/b.md"), report::Format::kMarkdown);
  EXPECT_EQ(report::format_of("b.html"), report::Format::kHtml);
  EXPECT_EQ(report::format_of("b.htm"), report::Format::kHtml);
  EXPECT_EQ(report::format_of("b.xml"), report::Format::kJunit);
  for (const char* bad : {"b.pdf", "b", "b.MD.txt", "md"}) EXPECT_THROW(report::format_of(bad), InputError) << bad;
}

TEST(Report, MarkdownLinksItsFiguresWrittenBesideIt) {
  const ScratchDir dir;
  const report::Figure extra{"contours", R"(<svg xmlns="http://www.w3.org/2000/svg"><g id="c"/></svg>)"};
  report::write_report(dir.path() / "r.md", result_of({H, H, U, H, H, H}), {extra});
  std::ifstream md(dir.path() / "r.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("![Relative margin of each deciding condition](r-figure-1.svg)"), std::string::npos) << text;
  EXPECT_NE(text.find("![contours](r-figure-2.svg)"), std::string::npos) << text;
  std::ifstream second(dir.path() / "r-figure-2.svg");
  const std::string svg((std::istreambuf_iterator<char>(second)), {});
  EXPECT_EQ(svg, extra.svg + "\n");  // standalone: keeps its namespace
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "r-figure-1.svg"));
}

}  // namespace
}  // namespace fbv::test
