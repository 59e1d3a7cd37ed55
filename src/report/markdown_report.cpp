// The report as GitHub-flavoured Markdown; figures are linked SVG files beside it.
#include <string_view>

#include "fbv/report/report.hpp"

namespace fbv::report {
namespace {

// Input text is literal: the characters Markdown (and the raw HTML it passes through) would
// interpret are backslash-escaped, | included for table cells, and line breaks become spaces.
std::string escape_markdown(std::string_view text) {
  std::string out;
  for (char ch : text) {
    if (ch == '\n' || ch == '\r') {
      out += ' ';
      continue;
    }
    if (std::string_view("\\`*_[]<>|&~$").find(ch) != std::string_view::npos) out += '\\';
    out += ch;
  }
  return out;
}

std::string table_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + escape_markdown(c) + " |";
  return s + "\n";
}

}  // namespace

std::string figure_file_name(const std::string& figure_stem, int i) {
  return figure_stem + "-figure-" + std::to_string(i) + ".svg";
}

std::string markdown_report(const Document& d, const std::string& figure_stem) {
  std::string md = "# " + escape_markdown(d.title) + "\n\n> **" + escape_markdown(d.verdict) + "**\n";
  int figure = 0;
  for (const auto& s : d.sections) {
    md += "\n## " + escape_markdown(s.title) + "\n\n";
    for (const auto& p : s.paragraphs) md += escape_markdown(p) + "\n\n";
    if (!s.table.header.empty()) {
      md += table_row(s.table.header) + "|";
      for (std::size_t i = 0; i < s.table.header.size(); ++i) md += "---|";
      md += "\n";
      for (const auto& row : s.table.rows) md += table_row(row);
      md += "\n";
    }
    for (const auto& item : s.items) md += "- " + escape_markdown(item) + "\n";
    if (!s.items.empty()) md += "\n";
    for (const auto& f : s.figures)
      md += "![" + escape_markdown(f.title) + "](" + figure_file_name(figure_stem, ++figure) + ")\n\n";
  }
  while (md.ends_with("\n\n")) md.pop_back();
  return md;
}

}  // namespace fbv::report
