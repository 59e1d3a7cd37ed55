// The report's own figure: one horizontal bar per deciding condition, its relative margin on a
// -100% .. +100% axis. Written as SVG text directly: a bar chart needs no plotting library.
#include <fmt/format.h>

#include <algorithm>

#include "fbv/report/report.hpp"

namespace fbv::report {
namespace {

constexpr int kWidth = 560, kRow = 22, kTop = 6, kLabelRight = 64, kZero = 250, kHalf = 170, kValueLeft = kZero + kHalf + 10;

const char* colour(Truth t) {
  switch (t) {
    case Truth::kHolds: return "#2e7d32";
    case Truth::kViolated: return "#c62828";
    case Truth::kUndecided: return "#9e9e9e";
  }
  return "#9e9e9e";
}

double x_of(double relative) { return kZero + kHalf * relative; }

}  // namespace

Figure margin_chart(const Result& r) {
  std::vector<const ConditionRow*> rows;
  for (const auto& c : r.conditions)
    if (c.decides) rows.push_back(&c);
  const int axis_y = kTop + kRow * static_cast<int>(rows.size()) + 2, height = axis_y + 18;
  const std::string title = "Relative margin of each deciding condition";
  std::string svg = fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" font-family="sans-serif" font-size="12">)"
      "\n<title>{2}</title>\n",
      kWidth, height, title);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ConditionRow& c = *rows[i];
    const Bounds m = relative_margin(c);
    // A decided margin is a bar from 0; an undecided one spans its enclosure (which contains 0).
    const bool span = c.truth == Truth::kUndecided;
    const double from = x_of(span ? m.lower : std::min(m.lower, 0.0)), to = x_of(span ? m.upper : std::max(m.upper, 0.0));
    const int y = kTop + kRow * static_cast<int>(i);
    const std::string value = span
                                  ? "[" + format_percent(m.lower) + ", " + format_percent(m.upper) + "]"
                                  : format_percent(m.lower);
    svg += fmt::format(R"(<text x="{}" y="{}" text-anchor="end">({})</text>)"
                       R"(<rect x="{:.1f}" y="{}" width="{:.1f}" height="14" fill="{}"><title>({}) {}: {}</title></rect>)"
                       R"(<text x="{}" y="{}">{}</text>)"
                       "\n",
                       kLabelRight, y + 14, escape_xml(c.id), from, y + 3, std::max(to - from, 1.0), colour(c.truth),
                       escape_xml(c.id), to_string(c.truth), value, kValueLeft, y + 14, value);
  }
  svg += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#444"/>)"
                     R"(<line x1="{3}" y1="{2}" x2="{4}" y2="{2}" stroke="#444"/>)"
                     "\n",
                     kZero, kTop, axis_y, x_of(-1), x_of(1));
  for (double tick : {-1.0, -0.5, 0.0, 0.5, 1.0})
    svg += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle" fill="#444">{}</text>)", x_of(tick), axis_y + 14,
                       format_percent(tick));
  return {title, svg + "\n</svg>"};
}

}  // namespace fbv::report
