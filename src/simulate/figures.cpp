#include "fbv/simulate/figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "fbv/report/svg_plot.hpp"

namespace fbv {
namespace {

constexpr std::array<const char*, 6> kColours{"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

struct Curve {
  int coordinate;
  std::vector<double> t, error;
};

// The curves of coordinates `which`, error = x - reference(result index), and the plot around them.
template <class Reference>
std::string error_figure(const RobotModel& robot, const std::vector<ScenarioResult>& results,
                         const std::vector<int>& which, const Reference& reference, const std::string& title,
                         const std::string& y_label) {
  std::vector<Curve> curves;
  double t_end = 0, extent = 0;
  for (std::size_t k = 0; k < results.size(); ++k)
    for (const int i : which) {
      Curve c{i, {}, {}};
      for (const auto& s : results[k].trajectory) {
        c.t.push_back(s.t);
        c.error.push_back(s.x[i] - reference(k, i));
        if (std::isfinite(c.error.back())) extent = std::max(extent, std::fabs(c.error.back()));
      }
      if (!c.t.empty()) t_end = std::max(t_end, c.t.back());
      curves.push_back(std::move(c));
    }
  if (extent == 0) extent = 1;
  svg::Plot plot(title, "t (s)", y_label, {0, t_end}, {-1.05 * extent, 1.05 * extent}, 720, 420);
  std::vector<bool> named(robot.nq(), false);
  for (const auto& c : curves) {
    svg::Style style;
    style.stroke = kColours[std::find(which.begin(), which.end(), c.coordinate) - which.begin()];
    style.stroke_width = 0.8;
    plot.line(c.t, c.error, style, named[c.coordinate] ? "" : robot.coordinates[c.coordinate].name);
    named[c.coordinate] = true;
  }
  return plot.render();
}

}  // namespace

std::string joint_error_figure(const RobotModel& robot, const std::vector<Scenario>& scenarios,
                               const std::vector<ScenarioResult>& results, const std::string& title) {
  std::vector<int> active;
  for (int j = 0; j < robot.n_active && j < static_cast<int>(kColours.size()); ++j) active.push_back(robot.n_passive + j);
  return error_figure(
      robot, results, active, [&](std::size_t k, int i) { return scenarios[k].target[i - robot.n_passive]; }, title,
      "x - x_d (rad)");
}

std::string base_angle_figure(const RobotModel& robot, const std::vector<ScenarioResult>& results,
                              const std::string& title) {
  std::vector<int> angles;
  for (int i = 0; i < robot.n_passive && angles.size() < kColours.size(); ++i)
    if (robot.coordinates[i].type == JointType::kRevolute) angles.push_back(i);
  return error_figure(
      robot, results, angles, [&](std::size_t k, int i) { return results[k].passive_equilibrium[i]; }, title,
      "x_p - x_p* (rad)");
}

}  // namespace fbv
