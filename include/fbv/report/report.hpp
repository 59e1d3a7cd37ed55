// Reports of a certification (`fbverify --certify ... --report FILE`, `fbverify report RESULT.json`):
// Markdown, one self-contained HTML file, and JUnit XML for CI. Every report is rendered from a
// Result, the result JSON as ResultFile reads it, so a saved result can be rendered later. The
// Markdown and HTML reports are one Document (sections in a fixed order: verdict, conditions,
// constants, lint, figures, domain, assumptions, inputs) written out twice; text from input files
// is escaped by the writers, never by the Document.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fbv/conditions/conditions.hpp"
#include "fbv/report/result_file.hpp"
#include "fbv/report/xml_escape.hpp"

namespace fbv::report {

// One sentence a controls engineer reads first: certified; not certified (a sufficient condition
// is violated for sure, which does not prove instability); or inconclusive, and which bound to
// tighten.
std::string verdict_sentence(const Result& r);
// For undecided conditions using these constants: which to tighten (loosest first), and how.
std::string what_to_tighten(const Result& r, const std::vector<std::string>& uses);
// What to do about one condition: nothing when it holds, its advice when violated, what to
// tighten and then its advice when undecided.
std::string advice_for(const Result& r, const ConditionRow& c);

// The margin relative to the larger finite one of |value| and |threshold| (conservative sides);
// clamped to [-1, 1]. For an undecided condition, both ends of its margin enclosure.
Bounds relative_margin(const ConditionRow& c);

// A figure to inline: `svg` is one complete <svg> element produced by fbverify itself (it is
// inlined as markup, not escaped); `title` is escaped.
struct Figure {
  std::string title, svg;
};
// The built-in figure: a bar per deciding condition of its relative margin, green / red / grey for
// holds / violated / undecided.
Figure margin_chart(const Result& r);

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row_tone;  // per row: holds, violated, undecided, info or "" (HTML colours)
  void add(std::vector<std::string> cells, std::string tone = "") {
    rows.push_back(std::move(cells));
    row_tone.push_back(std::move(tone));
  }
};
struct Section {
  explicit Section(std::string title = "") : title(std::move(title)) {}
  std::string title;
  std::vector<std::string> paragraphs;
  Table table;                   // empty header: none
  std::vector<std::string> items;  // a bullet list
  std::vector<Figure> figures;
};
struct Document {
  std::string title, verdict_tone, verdict;
  std::vector<Section> sections;
};
// The report's content; `figures` follow the built-in margin chart.
Document report_document(const Result& r, const std::vector<Figure>& figures = {});

// Markdown cannot inline SVG portably (GitHub strips it): figure i (from 1) is linked as
// `<figure_stem>-figure-<i>.svg`, which write_report writes beside the report.
std::string markdown_report(const Document& d, const std::string& figure_stem);
std::string figure_file_name(const std::string& figure_stem, int i);
// One file: inline CSS and SVG, no scripts, no URL.
std::string html_report(const Document& d);
// One <testcase> per condition; see junit_report.cpp for how undecided and informational
// conditions are reported.
std::string junit_report(const Result& r);

enum class Format { kMarkdown, kHtml, kJunit };
// By extension: .md, .html/.htm, .xml; anything else is an InputError.
Format format_of(const std::filesystem::path& file);
void write_report(const std::filesystem::path& file, const Result& r, const std::vector<Figure>& figures = {});

// Shared by the writers.
using fbv::escape_xml;                           // also HTML
std::string format_number(double x);            // 6 significant digits, -inf / +inf
std::string format_percent(double fraction);     // 3 significant digits
std::string format_bounds(const Bounds& b);     // one number when both sides print alike
std::string truth_label(const ConditionRow& c);  // holds / violated / undecided, "(info)" if not deciding

}  // namespace fbv::report
