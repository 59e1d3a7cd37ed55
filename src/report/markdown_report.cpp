// The report as GitHub-flavoured Markdown; figures are linked SVG files beside it.
#include <string_view>
#include <vector>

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
  return s;
}

}  // namespace

std::string figure_file_name(const std::string& figure_stem, int i) {
  return figure_stem + "-figure-" + std::to_string(i) + ".svg";
}

std::string markdown_report(const Document& d, const std::string& figure_stem) {
  // Blocks (heading, paragraph, table, list, image) are separated by one blank line.
  std::vector<std::string> blocks{"# " + escape_markdown(d.title), "> **" + escape_markdown(d.verdict) + "**"};
  int figure = 0;
  for (const auto& s : d.sections) {
    blocks.push_back("## " + escape_markdown(s.title));
    for (const auto& p : s.paragraphs) blocks.push_back(escape_markdown(p));
    if (!s.table.header.empty()) {
      std::string table = table_row(s.table.header) + "\n|";
      for (std::size_t i = 0; i < s.table.header.size(); ++i) table += "---|";
      for (const auto& row : s.table.rows) table += "\n" + table_row(row);
      blocks.push_back(table);
    }
    if (!s.items.empty()) {
      std::string list;
      for (const auto& item : s.items) list += (list.empty() ? "- " : "\n- ") + escape_markdown(item);
      blocks.push_back(list);
    }
    for (const auto& f : s.figures)
      blocks.push_back("![" + escape_markdown(f.title) + "](" + figure_file_name(figure_stem, ++figure) + ")");
  }
  std::string md;
  for (const auto& b : blocks) md += (md.empty() ? "" : "\n\n") + b;
  return md + "\n";
}

}  // namespace fbv::report
