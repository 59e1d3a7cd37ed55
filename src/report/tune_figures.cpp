#include "fbv/report/tune_figures.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "fbv/io/output_file.hpp"

namespace fbv {
namespace {

constexpr int kCurvePoints = 121, kGridPoints = 61;

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = lo + (hi - lo) * i / (n - 1);
  return v;
}

const svg::Style kBoundStyle{"#1f77b4", 1.8};
const svg::Style kChosenStyle{"#d62728", 1.5, "#d62728"};

std::string chosen_kd_label(const Tuning& t) { return fmt::format("alpha = {}, K_D = {}", t.alpha.text, t.K_D.text); }
std::string chosen_kp_label(const Tuning& t) {
  return fmt::format("alpha = {}, K_I = {}, K_P = {}", t.alpha.text, t.k_I.text, t.K_P.text);
}

Figure kd_figure(const TuneFigureData& d, const Tuning& t) {
  const double top = std::max(d.K_D_bound.back(), t.K_D.value.upper()) * 1.15;
  const std::string title = "Lower bound on lambda_min(K_D) over the alpha range (50)";
  svg::Plot p(title, "alpha", "lambda_min(K_D)", {d.alpha.front(), d.alpha.back()}, {0, top});
  p.line(d.alpha, d.K_D_bound, kBoundStyle, "bound (47): alpha lambda_max(H); valid gains lie above");
  p.marker(t.alpha.value.midpoint(), t.K_D.value.midpoint(), "chosen: " + chosen_kd_label(t), kChosenStyle);
  return {title, p.render()};
}

Figure kp_figure(const TuneFigureData& d, const Tuning& t) {
  const svg::Grid& g = d.K_P_bound;
  const double chosen = t.bounds.K_P.upper();
  const auto [z_min, z_max] = std::minmax_element(g.z.begin(), g.z.end());
  // Near alpha -> 0 the bound k_I/alpha grows without limit: contour up to a few times the choice.
  const std::vector<double> levels = svg::nice_ticks({*z_min, std::min(*z_max, 3 * chosen)}, 12);
  const std::string title = "Lower bound on lambda_min(K_P) over (alpha, lambda_min(K_I))";
  svg::Plot p(title, "alpha", "lambda_min(K_I)", {g.x.front(), g.x.back()}, {g.y.front(), g.y.back()});
  p.contours(g, levels, kBoundStyle);
  p.legend_entry("bound (46): alpha^2 lambda_max(H) + k_g + lambda_min(K_I)/alpha", kBoundStyle);
  p.marker(t.alpha.value.midpoint(), t.k_I.value.midpoint(), "chosen: " + chosen_kp_label(t), kChosenStyle);
  return {title, p.render()};
}

std::vector<Figure> figures_of(const TuneFigureData& d, const Tuning& t) { return {kd_figure(d, t), kp_figure(d, t)}; }

}  // namespace

TuneFigureData tune_figure_data(const ConditionConstants& c, const Tuning& t) {
  TuneFigureData d;
  const double lo = t.range.lower.upper(), hi = t.range.upper.lower();
  d.alpha = linspace(lo, hi, kCurvePoints);
  for (double a : d.alpha) d.K_D_bound.push_back(gain_bounds(c, Interval(a), t.k_I.value).K_D.upper());
  d.K_P_bound.x = linspace(lo, hi, kGridPoints);
  d.K_P_bound.y = linspace(0, 2 * t.k_I.value.upper(), kGridPoints);
  for (double k_I : d.K_P_bound.y)
    for (double a : d.K_P_bound.x) d.K_P_bound.z.push_back(gain_bounds(c, Interval(a), Interval(k_I)).K_P.upper());
  return d;
}

std::vector<Figure> tune_figures(const ConditionConstants& c, const Tuning& t) {
  return figures_of(tune_figure_data(c, t), t);
}

void write_tune_figures(const ConditionConstants& c, const Tuning& t, const std::filesystem::path& dir) {
  create_output_folder(dir, "figures");
  const TuneFigureData d = tune_figure_data(c, t);
  const std::vector<Figure> figures = figures_of(d, t);
  const char* names[] = {"tune-kd.svg", "tune-kp.svg"};
  for (std::size_t i = 0; i < figures.size(); ++i) write_output_file(dir / names[i], figures[i].svg, "figure");
  svg::write_csv(dir / "tune-kd.csv", {"alpha", "K_D_bound"}, {d.alpha, d.K_D_bound});
  std::vector<double> alpha, k_I;
  for (double y : d.K_P_bound.y)
    for (double x : d.K_P_bound.x) alpha.push_back(x), k_I.push_back(y);
  svg::write_csv(dir / "tune-kp.csv", {"alpha", "k_I", "K_P_bound"}, {alpha, k_I, d.K_P_bound.z});
}

}  // namespace fbv
