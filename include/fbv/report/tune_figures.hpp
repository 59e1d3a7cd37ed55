// The figures of fbverify tune, like the paper's Fig. 4: (a) the lower bound on lambda_min(K_D)
// versus alpha over the proven range (50); (b) contours of the lower bound on lambda_min(K_P)
// over (alpha, lambda_min(K_I)); the chosen point marked on both. The bounds plotted are the
// conservative (upper) sides of the enclosures tune uses. The HTML report inlines the SVG.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fbv/certify/tune.hpp"
#include "fbv/report/svg_plot.hpp"

namespace fbv {

struct Figure {
  std::string title, svg;
};

// The plotted data: the K_D curve, and the K_P bound on a grid (alpha along x, k_I along y).
struct TuneFigureData {
  std::vector<double> alpha, K_D_bound;
  svg::Grid K_P_bound;
};
// Requires t.status == kProven.
TuneFigureData tune_figure_data(const ConditionConstants& c, const Tuning& t);

// {K_D figure, K_P figure}.
std::vector<Figure> tune_figures(const ConditionConstants& c, const Tuning& t);

// DIR/tune-kd.svg, DIR/tune-kp.svg and the data as DIR/tune-kd.csv (alpha,K_D_bound) and
// DIR/tune-kp.csv (alpha,k_I,K_P_bound: one row per grid point). Creates DIR.
void write_tune_figures(const ConditionConstants& c, const Tuning& t, const std::filesystem::path& dir);

}  // namespace fbv
