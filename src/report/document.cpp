// The content of the Markdown and HTML reports, in the order a reader needs it.
#include <fmt/format.h>

#include "fbv/report/report.hpp"

namespace fbv::report {
namespace {

const char* verdict_tone(Verdict v) {
  return to_string(v == Verdict::kCertified ? Truth::kHolds : v == Verdict::kNotCertified ? Truth::kViolated : Truth::kUndecided);
}

std::string run_summary(const Result& r) {
  std::string s = "Model " + (r.model.empty() ? std::string("(unnamed)") : r.model);
  if (!r.model_file.empty()) s += " (" + r.model_file + ")";
  if (!r.gains_file.empty()) s += ", gains " + r.gains_file;
  s += ", alpha = " + format_number(r.alpha) + (r.alpha_chosen ? " (chosen by fbverify: the gains file gives none)" : "");
  if (!r.tool_version.empty()) s += ", fbverify " + r.tool_version;
  return s + ".";
}

Section conditions_section(const Result& r) {
  Section s{"Conditions (45)-(50)"};
  s.paragraphs = {run_summary(r),
                  "Each condition is value > threshold, decided on certified enclosures [lower, upper]: it holds when the "
                  "margin = value - threshold is certainly positive, is violated when it cannot be positive, and is "
                  "undecided when its enclosure contains 0. (info) rows are shown for comparison and decide nothing."};
  s.table.header = {"Condition", "Statement", "Verdict", "Value", "Threshold", "Margin", "Advice"};
  for (const auto& c : r.conditions) {
    s.table.add({"(" + c.id + ")", c.statement, truth_label(c), format_bounds(c.value), format_bounds(c.threshold),
                 format_bounds(c.margin), advice_for(r, c)},
                c.decides ? to_string(c.truth) : "info");
  }
  return s;
}

std::string witness_text(const ConstantRow& k) {
  std::string s;
  for (const auto& [coordinate, v] : k.witness) s += (s.empty() ? "" : ", ") + coordinate + " = " + format_number(v);
  return s;
}

Section constants_section(const Result& r) {
  Section s{"Constants"};
  s.paragraphs = {"Enclosures [lower, upper] of the exact constants over the domain: for a supremum the lower end is "
                  "attained at the witness and the upper end is proven; for an infimum the other way round."};
  s.table.header = {"Constant", "Sense", "Enclosure", "Relative gap", "Status", "Witness", "Note"};
  for (const auto& k : r.constants) {
    s.table.add({k.name, k.sense, format_bounds(k.enclosure),
                 format_percent(k.relative_gap()), k.status,
                 witness_text(k), k.note},
                k.status == "not_proven" ? "violated" : "");
  }
  return s;
}

Section lint_section(const Result& r) {
  Section s{"Lint findings"};
  for (const auto& l : r.lint) s.items.push_back(l.text());
  if (s.items.empty()) s.paragraphs = {"None."};
  return s;
}

Section domain_section(const Result& r) {
  Section s{"Domain"};
  s.paragraphs = {"The declared domain D: the certificate says nothing outside it."};
  s.table.header = {"Coordinate", "Range"};
  for (const auto& [coordinate, range] : r.domain)
    s.table.add({coordinate, "[" + format_number(range.lower) + ", " + format_number(range.upper) + "]"});
  return s;
}

}  // namespace

Document report_document(const Result& r, const std::vector<Figure>& figures) {
  Document d;
  d.title = "fbverify certification" + (r.model.empty() ? std::string() : ": " + r.model);
  d.verdict = verdict_sentence(r);
  d.verdict_tone = verdict_tone(r.verdict);
  d.sections.push_back(conditions_section(r));
  d.sections.push_back(constants_section(r));
  d.sections.push_back(lint_section(r));

  Section figs{"Figures"};
  figs.paragraphs = {"Relative margin: the margin over the larger finite one of |value| and |threshold|, clamped to "
                     "+-100%; an undecided condition's grey bar spans its margin's enclosure."};
  figs.figures.push_back(margin_chart(r));
  figs.figures.insert(figs.figures.end(), figures.begin(), figures.end());
  d.sections.push_back(figs);

  d.sections.push_back(domain_section(r));
  Section assumptions{"Assumptions"};
  assumptions.items = r.assumptions.empty() ? certification_assumptions() : r.assumptions;
  d.sections.push_back(assumptions);
  if (!r.sha256.empty()) {
    Section inputs{"Inputs"};
    inputs.table.header = {"File", "SHA-256"};
    for (const auto& [file, hash] : r.sha256) inputs.table.add({file, hash});
    d.sections.push_back(inputs);
  }
  return d;
}

}  // namespace fbv::report
