#include "fbv/report/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>

#include "fbv/io/input_error.hpp"
#include "fbv/report/xml_escape.hpp"

namespace fbv::svg {
namespace {

constexpr double kLeft = 72, kRight = 16, kTop = 36, kBottom = 52;
constexpr double kCharWidth = 6.6;

std::string style_attributes(const Style& s) {
  std::string a = fmt::format(R"(stroke="{}" stroke-width="{}" fill="{}")", escape_xml(s.stroke), s.stroke_width,
                              escape_xml(s.fill));
  if (s.fill != "none" && s.fill_opacity < 1) a += fmt::format(R"( fill-opacity="{}")", s.fill_opacity);
  if (!s.dash.empty()) a += fmt::format(R"( stroke-dasharray="{}")", escape_xml(s.dash));
  return a;
}

std::string tick_label(double v) {
  if (v == 0) return "0";
  return fmt::format("{:.4g}", v);
}

}  // namespace

std::vector<double> nice_ticks(Range r, int target) {
  const double span = r.hi - r.lo;
  if (!(span > 0) || !std::isfinite(span)) return {r.lo};
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(r.lo / step) * step; t <= r.hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

Plot::Plot(std::string title, std::string x_label, std::string y_label, Range x, Range y, int width, int height)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)), x_(x), y_(y),
      width_(width), height_(height) {}

double Plot::px(double x) const { return kLeft + (x - x_.lo) / (x_.hi - x_.lo) * (width_ - kLeft - kRight); }
double Plot::py(double y) const { return height_ - kBottom - (y - y_.lo) / (y_.hi - y_.lo) * (height_ - kTop - kBottom); }

void Plot::line(const std::vector<double>& x, const std::vector<double>& y, const Style& style, const std::string& legend) {
  std::string points;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) points += fmt::format("{:.2f},{:.2f} ", px(x[i]), py(y[i]));
  Style s = style;
  s.fill = "none";
  body_ += fmt::format(R"(<polyline points="{}" {}/>)", points, style_attributes(s)) + "\n";
  if (!legend.empty()) legend_.emplace_back(legend, s);
}

void Plot::polygon(const std::vector<double>& x, const std::vector<double>& y, const Style& style,
                   const std::string& legend) {
  std::string points;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    points += fmt::format("{:.2f},{:.2f} ", px(x[i]), py(y[i]));
  body_ += fmt::format(R"(<polygon points="{}" {}/>)", points, style_attributes(style)) + "\n";
  if (!legend.empty()) legend_.emplace_back(legend, style);
}

void Plot::rectangle(Range x, Range y, const Style& style) {
  const double left = px(std::max(x.lo, x_.lo)), right = px(std::min(x.hi, x_.hi));
  const double top = py(std::min(y.hi, y_.hi)), bottom = py(std::max(y.lo, y_.lo));
  if (!(right > left) || !(bottom > top)) return;
  body_ += fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" {}/>)", left, top, right - left,
                       bottom - top, style_attributes(style)) +
           "\n";
}

std::vector<Segment> contour_segments(const Grid& g, double level) {
  std::vector<Segment> segments;
  // The crossing of `level` on the edge between grid points a and b.
  auto crossing = [level](double xa, double ya, double za, double xb, double yb, double zb) {
    const double t = (level - za) / (zb - za);
    return std::array<double, 2>{xa + t * (xb - xa), ya + t * (yb - ya)};
  };
  for (std::size_t j = 0; j + 1 < g.y.size(); ++j) {
    for (std::size_t i = 0; i + 1 < g.x.size(); ++i) {
      const double x0 = g.x[i], x1 = g.x[i + 1], y0 = g.y[j], y1 = g.y[j + 1];
      const double z[4] = {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
      if (!std::all_of(z, z + 4, [](double v) { return std::isfinite(v); })) continue;
      const double cx[4] = {x0, x1, x1, x0}, cy[4] = {y0, y0, y1, y1};
      // Crossings on the four edges (bottom, right, top, left), in order around the cell.
      std::vector<std::array<double, 2>> points;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        if ((z[a] < level) != (z[b] < level)) points.push_back(crossing(cx[a], cy[a], z[a], cx[b], cy[b], z[b]));
      }
      // Saddle: pairing (bottom, right), (top, left) cuts off corners 1 and 3, which is right when
      // the cell centre lies on the side of corners 0 and 2; otherwise cut off corners 0 and 2.
      if (points.size() == 4 && ((z[0] + z[1] + z[2] + z[3]) / 4 < level) != (z[0] < level))
        std::rotate(points.begin(), points.begin() + 1, points.end());
      for (std::size_t k = 0; k + 1 < points.size(); k += 2)
        segments.push_back({points[k][0], points[k][1], points[k + 1][0], points[k + 1][1]});
    }
  }
  return segments;
}

void Plot::contours(const Grid& g, const std::vector<double>& levels, const Style& style, bool label) {
  const Style line_style{style.stroke, style.stroke_width, "none", 1, style.dash};
  for (double level : levels) {
    const auto segments = contour_segments(g, level);
    if (segments.empty()) continue;
    std::string path;
    for (const auto& s : segments) path += fmt::format("M{:.2f},{:.2f}L{:.2f},{:.2f}", px(s.x0), py(s.y0), px(s.x1), py(s.y1));
    body_ += fmt::format(R"(<path d="{}" {}/>)", path, style_attributes(line_style)) + "\n";
    // The label goes on the segment nearest the plot's centre, away from the crowded axes.
    const double mx = (x_.lo + x_.hi) / 2, my = (y_.lo + y_.hi) / 2;
    const auto nearest = std::min_element(segments.begin(), segments.end(), [&](const Segment& a, const Segment& b) {
      return std::hypot((px(a.x0) - px(mx)), (py(a.y0) - py(my))) < std::hypot((px(b.x0) - px(mx)), (py(b.y0) - py(my)));
    });
    if (label)
      body_ += fmt::format(R"(<text x="{:.2f}" y="{:.2f}" font-size="10" fill="{}">{}</text>)", px(nearest->x0) + 2,
                           py(nearest->y0) - 2, escape_xml(style.stroke), escape_xml(tick_label(level))) +
               "\n";
  }
}

void Plot::marker(double x, double y, const std::string& label, const Style& style) {
  body_ += fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="4" {}/>)", px(x), py(y), style_attributes(style)) + "\n";
  if (!label.empty())
    body_ += fmt::format(R"(<text x="{:.2f}" y="{:.2f}" font-size="11">{}</text>)", px(x) + 6, py(y) - 6,
                         escape_xml(label)) +
             "\n";
}

void Plot::legend_entry(const std::string& text, const Style& style) { legend_.emplace_back(text, style); }

std::string Plot::render() const {
  const double left = kLeft, right = width_ - kRight, top = kTop, bottom = height_ - kBottom;
  std::string s = fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" font-family="sans-serif">)",
      width_, height_);
  s += "\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += fmt::format(R"(<text x="{:.1f}" y="22" font-size="14" text-anchor="middle">{}</text>)", (left + right) / 2,
                   escape_xml(title_)) +
       "\n";
  // The data is clipped to the axes so that curves leaving the range do not cover the labels.
  s += fmt::format(R"(<clipPath id="plot-area"><rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}"/></clipPath>)",
                   left, top, right - left, bottom - top) +
       "\n";
  s += "<g clip-path=\"url(#plot-area)\">\n" + body_ + "</g>\n";
  s += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="none" stroke="black"/>)", left, top,
                   right - left, bottom - top) +
       "\n";
  for (double t : nice_ticks(x_)) {
    s += fmt::format(R"(<line x1="{0:.2f}" y1="{1:.1f}" x2="{0:.2f}" y2="{2:.1f}" stroke="black"/>)", px(t), bottom,
                     bottom + 5);
    s += fmt::format(R"(<text x="{:.2f}" y="{:.1f}" font-size="11" text-anchor="middle">{}</text>)", px(t), bottom + 18,
                     tick_label(t)) +
         "\n";
  }
  for (double t : nice_ticks(y_)) {
    s += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.2f}" x2="{2:.1f}" y2="{1:.2f}" stroke="black"/>)", left - 5, py(t),
                     left);
    s += fmt::format(R"(<text x="{:.1f}" y="{:.2f}" font-size="11" text-anchor="end">{}</text>)", left - 8, py(t) + 4,
                     tick_label(t)) +
         "\n";
  }
  s += fmt::format(R"(<text x="{:.1f}" y="{}" font-size="12" text-anchor="middle">{}</text>)", (left + right) / 2,
                   height_ - 12, escape_xml(x_label_)) +
       "\n";
  s += fmt::format(R"svg(<text x="16" y="{0:.1f}" font-size="12" text-anchor="middle" transform="rotate(-90 16 {0:.1f})">{1}</text>)svg",
                   (top + bottom) / 2, escape_xml(y_label_)) +
       "\n";
  // SVG has no text metrics: a legend line is taken as wide as kCharWidth per character (at
  // font-size 11, above the average advance of sans-serif faces), and the legend moves left until
  // its longest line ends inside the figure.
  std::size_t longest = 0;
  for (const auto& entry : legend_) longest = std::max(longest, entry.first.size());
  const double lx = std::max(left + 4, std::min(right - 170, width_ - 4 - 24 - kCharWidth * static_cast<double>(longest)));
  double ly = top + 14;
  for (const auto& [text, style] : legend_) {
    if (style.fill != "none")
      s += fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="18" height="10" {}/>)", lx, ly - 9, style_attributes(style));
    else
      s += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" {}/>)", lx, ly - 4, lx + 18, ly - 4,
                       style_attributes(style));
    s += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="11">{}</text>)", lx + 24, ly, escape_xml(text)) + "\n";
    ly += 16;
  }
  return s + "</svg>\n";
}

void write_csv(const std::filesystem::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns) {
  std::ofstream out(file);
  if (!out) throw InputError({file.string()}, "cannot write this file: check that its folder exists and is writable");
  for (std::size_t c = 0; c < header.size(); ++c) out << (c ? "," : "") << header[c];
  out << "\n";
  std::size_t rows = 0;
  for (const auto& column : columns) rows = std::max(rows, column.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) out << ",";
      if (r < columns[c].size()) out << fmt::format("{:.17g}", columns[c][r]);
    }
    out << "\n";
  }
}

}  // namespace fbv::svg
