#include "fbv/report/region_figures.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fbv/io/output_file.hpp"
#include "fbv/report/svg_plot.hpp"

namespace fbv {
namespace {

// The slice's curve xi = level as y(x) (xi increases in both norms), for the shaded region.
std::vector<double> level_curve(const XiCoefficients& k, Slice s, double level, const std::vector<double>& xs,
                                double y_max) {
  std::vector<double> ys;
  for (double x : xs) {
    auto at = [&](double y) {
      const Norms n = s == Slice::kActiveRest ? Norms{x, 0, y, 0} : Norms{0, x, 0, y};
      return xi(k, n);
    };
    if (!(at(0) < level)) {
      ys.push_back(0);
      continue;
    }
    double lo = 0, hi = y_max;
    if (at(hi) < level) {
      ys.push_back(hi);
      continue;
    }
    for (int i = 0; i < 60; ++i) (at(0.5 * (lo + hi)) < level ? lo : hi) = 0.5 * (lo + hi);
    ys.push_back(lo);
  }
  return ys;
}

// One figure of a slice over [0, x_max] x [0, y_max], written as <stem>.svg, .csv, -cells.csv.
void write_figure(const RegionResult& r, const SliceRegion& s, const std::filesystem::path& dir,
                  const std::string& stem, double x_max, double y_max) {
  const bool active = s.slice == Slice::kActiveRest;
  const std::string part = active ? "p" : "a";
  const std::string xl = fmt::format("||x~_{}||", part), yl = fmt::format("||xdot_{}||", part);
  svg::Plot plot(fmt::format("xi (59), {} ({})", to_string(s.slice), r.guaranteed ? "guaranteed region" : "NOT guaranteed"),
                 xl, yl, {0, x_max}, {0, y_max});
  const int n = 41;  // xi is a smooth quadratic: 41 x 41 samples draw its contours
  svg::Grid grid;
  for (int i = 0; i < n; ++i) grid.x.push_back(x_max * i / (n - 1)), grid.y.push_back(y_max * i / (n - 1));
  std::vector<double> cx, cy, cxi, csound, cell;
  for (double y : grid.y)
    for (double x : grid.x) {
      const Norms p = active ? Norms{x, 0, y, 0} : Norms{0, x, 0, y};
      grid.z.push_back(xi(r.xi_paper, p));
      cx.push_back(x), cy.push_back(y), cxi.push_back(grid.z.back()), csound.push_back(xi(r.xi_sound, p));
      cell.push_back(ell(r.constants, p));
    }
  std::vector<double> xs;
  for (int i = 0; i <= 200; ++i) xs.push_back(x_max * i / 200);
  const svg::Style green{"#2ca02c", 1.5, "#2ca02c", 0.35, ""};
  if (r.guaranteed) {
    std::vector<double> px = xs, py = level_curve(r.xi_sound, s.slice, r.sound.level, xs, y_max);
    px.push_back(0), py.push_back(0);
    plot.polygon(px, py, green, fmt::format("guaranteed: xi_sound < {:.4g}", r.sound.level));
  }
  const svg::Style red{"#d62728", 0.2, "#d62728", 0.5, ""};
  const auto cells = ell_unproven_cells(r.constants, s.slice, x_max, y_max, 7);
  for (const auto& c : cells) plot.rectangle({c[0], c[1]}, {c[2], c[3]}, red);
  plot.legend_entry("l > 0 not excluded", red);
  double z_max = 0;
  for (double z : grid.z) z_max = std::fmax(z_max, z);
  std::vector<double> levels;
  for (double t : svg::nice_ticks({0, z_max}, 6))
    if (t > 0 && t < z_max) levels.push_back(t);
  plot.contours(grid, levels, {"#7f7f7f", 0.8, "none", 1, ""});
  plot.legend_entry("xi contours", {"#7f7f7f", 0.8, "none", 1, ""});
  if (s.paper.level > 0 && std::isfinite(s.paper.level)) {
    const svg::Style dashed{"#1f77b4", 1.8, "none", 1, "5 3"};
    plot.line(xs, level_curve(r.xi_paper, s.slice, s.paper.level, xs, y_max), dashed,
              fmt::format("paper's construction: xi = {:.4g}{}", s.paper.level, r.guaranteed ? "" : " (not guaranteed)"));
  }
  write_output_file(dir / (stem + ".svg"), plot.render(), "figure");
  svg::write_csv(dir / (stem + ".csv"), {xl, yl, "xi_paper", "xi_sound", "ell"}, {cx, cy, cxi, csound, cell});
  std::vector<double> c0, c1, c2, c3;
  for (const auto& c : cells) c0.push_back(c[0]), c1.push_back(c[1]), c2.push_back(c[2]), c3.push_back(c[3]);
  svg::write_csv(dir / (stem + "-cells.csv"), {xl + " lo", xl + " hi", yl + " lo", yl + " hi"}, {c0, c1, c2, c3});
}

// region-<slice>.svg shows the larger of the two regions and its surroundings (2.5 times it,
// within the search box); when the guaranteed region is under a tenth of that view, it gets its
// own figure, region-<slice>-sound.svg, at 2.5 times its extent.
void write_slice_figures(const RegionResult& r, const SliceRegion& s, const std::filesystem::path& dir) {
  const bool active = s.slice == Slice::kActiveRest;
  const SearchBox box = search_box(r.constants, s.slice, false);
  const int ix = active ? 0 : 1, iy = active ? 2 : 3;
  auto x_of = [&](const Norms& n) { return active ? n.xp : n.xa; };
  auto y_of = [&](const Norms& n) { return active ? n.vp : n.va; };
  auto view = [](double extent, double limit) { return extent > 0 ? std::fmin(2.5 * extent, limit) : limit; };
  const double sx = x_of(s.sound_rectangle.extent), sy = y_of(s.sound_rectangle.extent);
  const double x_max = view(std::fmax(x_of(s.paper_rectangle.extent), sx), box.extent[ix]);
  const double y_max = view(std::fmax(y_of(s.paper_rectangle.extent), sy), box.extent[iy]);
  const std::string stem = fmt::format("region-{}", to_string(s.slice));
  write_figure(r, s, dir, stem, x_max, y_max);
  if (r.guaranteed && sx > 0 && sy > 0 && (sx < 0.1 * x_max || sy < 0.1 * y_max))
    write_figure(r, s, dir, stem + "-sound", view(sx, box.extent[ix]), view(sy, box.extent[iy]));
}

}  // namespace

void write_region_figures(const RegionResult& r, const std::filesystem::path& dir) {
  for (const auto& s : r.slices) write_slice_figures(r, s, dir);
}

}  // namespace fbv
