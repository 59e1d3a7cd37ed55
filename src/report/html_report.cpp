// The report as one self-contained HTML page: inline CSS and SVG, no script, no URL.
#include "fbv/report/report.hpp"

namespace fbv::report {
namespace {

constexpr const char* kStyle = R"(
body { font-family: system-ui, sans-serif; color: #222; max-width: 80rem; margin: 2rem auto; padding: 0 1rem; }
.verdict { font-size: 1.15rem; padding: .8rem 1rem; border-left: .4rem solid #9e9e9e; background: #f5f5f5; }
.verdict.holds { border-color: #2e7d32; background: #e8f5e9; }
.verdict.violated { border-color: #c62828; background: #ffebee; }
table { border-collapse: collapse; font-size: .9rem; margin: .5rem 0 1rem; }
th, td { border: 1px solid #ccc; padding: .25rem .5rem; text-align: left; vertical-align: top; }
th { background: #eee; }
tr.holds td:nth-child(3) { color: #2e7d32; font-weight: bold; }
tr.violated td:nth-child(3) { color: #c62828; font-weight: bold; }
tr.undecided td:nth-child(3) { color: #6d6d6d; font-weight: bold; }
tr.violated { background: #fff5f5; }
tr.info { color: #777; }
figure { margin: 1rem 0; }
figcaption { font-size: .9rem; color: #555; }
)";

// Standalone SVG files need their namespace declaration; inline SVG in HTML does not, and without
// it the page contains no URL at all.
std::string inline_svg(std::string svg) {
  for (const std::string attribute : {R"( xmlns="http://www.w3.org/2000/svg")", R"( xmlns:xlink="http://www.w3.org/1999/xlink")"})
    for (auto at = svg.find(attribute); at != std::string::npos; at = svg.find(attribute)) svg.erase(at, attribute.size());
  return svg;
}

std::string table_html(const Table& t) {
  std::string h = "<table>\n<thead><tr>";
  for (const auto& c : t.header) h += "<th>" + escape_xml(c) + "</th>";
  h += "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::string tone = i < t.row_tone.size() ? t.row_tone[i] : "";
    h += tone.empty() ? "<tr>" : "<tr class=\"" + escape_xml(tone) + "\">";
    for (const auto& c : t.rows[i]) h += "<td>" + escape_xml(c) + "</td>";
    h += "</tr>\n";
  }
  return h + "</tbody>\n</table>\n";
}

}  // namespace

std::string html_report(const Document& d) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape_xml(d.title) +
                  "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" + escape_xml(d.title) +
                  "</h1>\n<p class=\"verdict " + escape_xml(d.verdict_tone) + "\">" + escape_xml(d.verdict) + "</p>\n";
  for (const auto& s : d.sections) {
    h += "<h2>" + escape_xml(s.title) + "</h2>\n";
    for (const auto& p : s.paragraphs) h += "<p>" + escape_xml(p) + "</p>\n";
    if (!s.table.header.empty()) h += table_html(s.table);
    if (!s.items.empty()) {
      h += "<ul>\n";
      for (const auto& item : s.items) h += "<li>" + escape_xml(item) + "</li>\n";
      h += "</ul>\n";
    }
    for (const auto& f : s.figures)
      h += "<figure>\n" + inline_svg(f.svg) + "\n<figcaption>" + escape_xml(f.title) + "</figcaption>\n</figure>\n";
  }
  return h + "</body>\n</html>\n";
}

}  // namespace fbv::report
