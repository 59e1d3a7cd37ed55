// The verdict as JUnit XML, so that a CI shows each condition as a test.
//   holds                 -> a passing test case
//   violated              -> <failure>: the gains fail a condition for sure
//   undecided             -> <error>, not <skipped>: CI systems count skipped tests as green, and a
//                            gate must not pass on an inconclusive verdict; "error" also says the
//                            check itself could not conclude, which is what happened
//   (info), not deciding  -> <skipped>: the printed form of (46) is shown for comparison only
// The suite's properties carry the verdict and the inputs; <system-out> the verdict sentence and
// the lint findings.
#include <fmt/format.h>

#include "fbv/report/report.hpp"

namespace fbv::report {
namespace {

std::string attribute(const std::string& name, const std::string& value) { return " " + name + "=\"" + escape_xml(value) + "\""; }

std::string property(const std::string& name, const std::string& value) {
  return "      <property" + attribute("name", name) + attribute("value", value) + "/>\n";
}

std::string enclosures(const ConditionRow& c) {
  return "value " + format_bounds(c.value) + ", threshold " + format_bounds(c.threshold) + ", margin " + format_bounds(c.margin);
}

std::string testcase(const Result& r, const ConditionRow& c, const std::string& classname) {
  std::string x = "    <testcase" + attribute("classname", classname) + attribute("name", "(" + c.id + ") " + c.statement);
  if (!c.decides) return x + ">\n      <skipped" + attribute("message", "for comparison only, decides nothing: " + std::string(to_string(c.truth))) + "/>\n    </testcase>\n";
  switch (c.truth) {
    case Truth::kHolds: return x + "/>\n";
    case Truth::kViolated:
      return x + ">\n      <failure type=\"violated\"" + attribute("message", "violated for sure: " + enclosures(c)) + ">" +
             escape_xml(advice_for(r, c)) + "</failure>\n    </testcase>\n";
    case Truth::kUndecided:
      return x + ">\n      <error type=\"undecided\"" + attribute("message", "undecided, the margin's enclosure contains 0: " + enclosures(c)) +
             ">" + escape_xml(advice_for(r, c)) + "</error>\n    </testcase>\n";
  }
  return x + "/>\n";
}

}  // namespace

std::string junit_report(const Result& r) {
  int failures = 0, errors = 0, skipped = 0;
  for (const auto& c : r.conditions) {
    if (!c.decides)
      ++skipped;
    else if (c.truth == Truth::kViolated)
      ++failures;
    else if (c.truth == Truth::kUndecided)
      ++errors;
  }
  const std::string classname = "fbverify." + (r.model.empty() ? std::string("model") : r.model);
  const std::string counts = fmt::format(R"( tests="{}" failures="{}" errors="{}" skipped="{}")", r.conditions.size(), failures,
                                         errors, skipped);
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites" + attribute("name", "fbverify") + counts +
                  ">\n  <testsuite" + attribute("name", classname) + counts + ">\n    <properties>\n";
  x += property("verdict", to_string(r.verdict)) + property("alpha", format_number(r.alpha));
  if (!r.model_file.empty()) x += property("model_file", r.model_file);
  if (!r.gains_file.empty()) x += property("gains_file", r.gains_file);
  if (!r.tool_version.empty()) x += property("tool_version", r.tool_version);
  x += "    </properties>\n";
  for (const auto& c : r.conditions) x += testcase(r, c, classname);
  std::string out = verdict_sentence(r) + "\n";
  for (const auto& l : r.lint) out += l.text() + "\n";
  return x + "    <system-out>" + escape_xml(out) + "</system-out>\n  </testsuite>\n</testsuites>\n";
}

}  // namespace fbv::report
