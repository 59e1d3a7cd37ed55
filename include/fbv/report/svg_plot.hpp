// A small 2-D plot written directly as SVG text: axes with ticks, polylines, filled polygons and
// rectangles (shaded regions), contour lines of a sampled grid, markers and a legend. fbverify's
// figures (tune, region, simulation) are plain curves and contours; a plotting dependency would
// be heavier than this file, and SVG keeps the HTML report self-contained.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fbv::svg {

struct Range {
  double lo = 0, hi = 1;
};

struct Style {
  std::string stroke = "#1f77b4";
  double stroke_width = 1.5;
  std::string fill = "none";
  double fill_opacity = 1.0;
  std::string dash;  // SVG stroke-dasharray, e.g. "4 2"
};

// Values z(x_i, y_j) on a rectangular grid, stored row by row (j outer).
struct Grid {
  std::vector<double> x, y, z;
  double at(std::size_t i, std::size_t j) const { return z[j * x.size() + i]; }
};

// A straight piece of a contour line, in data coordinates.
struct Segment {
  double x0, y0, x1, y1;
};
// The contour z = level by marching squares (saddles decided by the cell centre); cells with a
// non-finite corner are left out.
std::vector<Segment> contour_segments(const Grid& grid, double level);

class Plot {
 public:
  Plot(std::string title, std::string x_label, std::string y_label, Range x, Range y, int width = 640,
       int height = 420);

  void line(const std::vector<double>& x, const std::vector<double>& y, const Style& style, const std::string& legend = "");
  void polygon(const std::vector<double>& x, const std::vector<double>& y, const Style& style,
               const std::string& legend = "");
  void rectangle(Range x, Range y, const Style& style);
  // Contour lines by marching squares; each level is labelled with its value when label is set.
  void contours(const Grid& grid, const std::vector<double>& levels, const Style& style, bool label = true);
  void marker(double x, double y, const std::string& label, const Style& style);
  // A legend entry without a drawn element (e.g. for rectangles sharing one style).
  void legend_entry(const std::string& text, const Style& style);

  std::string render() const;

 private:
  double px(double x) const;
  double py(double y) const;
  std::string title_, x_label_, y_label_;
  Range x_, y_;
  int width_, height_;
  std::string body_;
  std::vector<std::pair<std::string, Style>> legend_;
};

// Ticks at 1, 2 or 5 times a power of ten, about `target` of them across the range.
std::vector<double> nice_ticks(Range r, int target = 6);
std::string escape_xml(const std::string& text);

// The data behind a figure, as CSV with a header row; columns may differ in length (short ones
// leave empty cells).
void write_csv(const std::filesystem::path& file, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& columns);

}  // namespace fbv::svg
