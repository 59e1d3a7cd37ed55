#include "fbv/govern/move_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "fbv/io/output_file.hpp"
#include "fbv/report/svg_plot.hpp"

namespace fbv {
namespace {

constexpr std::array<const char*, 6> kColours{"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::vector<double> log_w(const MoveTrace& m) {
  std::vector<double> y;
  for (double w : m.w) y.push_back(std::log10(std::fmax(w, 1e-12)));
  return y;
}

std::vector<double> component(const std::vector<Eigen::VectorXd>& v, Eigen::Index j) {
  std::vector<double> c;
  for (const auto& x : v) c.push_back(x[j]);
  return c;
}

svg::Range span(std::initializer_list<const std::vector<double>*> series, double pad) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto* s : series)
    for (double v : *s)
      if (std::isfinite(v)) lo = std::fmin(lo, v), hi = std::fmax(hi, v);
  if (!(lo < hi)) lo -= 1, hi += 1;
  return {lo - pad * (hi - lo), hi + pad * (hi - lo)};
}

double end_time(const MoveComparison& m) {
  return std::fmax(m.governed.t.empty() ? 0.0 : m.governed.t.back(), m.step.t.empty() ? 0.0 : m.step.t.back());
}

std::string joint(const RobotModel& robot, Eigen::Index j) { return robot.coordinates[robot.n_passive + j].name; }

// Every k-th sample and the last, k such that at most kMaxPoints remain: the figures and their
// CSVs stay small (a governed rover move is ~50 000 samples).
constexpr std::size_t kMaxPoints = 600;
MoveTrace thinned(const MoveTrace& m) {
  const std::size_t k = std::max<std::size_t>(1, (m.t.size() + kMaxPoints - 1) / kMaxPoints);
  MoveTrace out = m;
  out.t.clear(), out.w.clear(), out.x_a.clear(), out.x_p.clear(), out.set_point.clear();
  for (std::size_t i = 0; i < m.t.size(); ++i)
    if (i % k == 0 || i + 1 == m.t.size()) {
      out.t.push_back(m.t[i]);
      out.w.push_back(m.w[i]);
      out.x_a.push_back(m.x_a[i]);
      out.x_p.push_back(m.x_p[i]);
      out.set_point.push_back(m.set_point[i]);
    }
  return out;
}

}  // namespace

std::string lyapunov_figure(const RobotModel&, const MoveComparison& m, const std::string& title) {
  const std::vector<double> governed = log_w(m.governed), step = log_w(m.step), zero{0.0, 0.0};
  svg::Range y = span({&governed, &step, &zero}, 0.05);
  const double t_end = end_time(m);
  svg::Plot plot(title, "t (s)", "log10(W / level)", {0, t_end}, y, 720, 420);
  plot.line({0, t_end}, zero, {.stroke = "#2ca02c", .stroke_width = 1.0, .dash = "5 3"}, "level: the proven region is below");
  if (!governed.empty()) plot.line(m.governed.t, governed, {.stroke = "#1f77b4", .stroke_width = 1.2}, "governed");
  plot.line(m.step.t, step, {.stroke = "#d62728", .stroke_width = 1.2}, "plain step");
  return plot.render();
}

std::string schedule_figure(const RobotModel& robot, const MoveComparison& m, const std::string& title) {
  std::vector<std::vector<double>> all;
  const Eigen::Index na = robot.n_active;
  for (Eigen::Index j = 0; j < na; ++j) {
    all.push_back(component(m.governed.x_a, j));
    all.push_back(component(m.governed.set_point, j));
    all.push_back(component(m.step.x_a, j));
  }
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : all) {
    const svg::Range r = span({&s}, 0.0);
    lo = std::fmin(lo, r.lo), hi = std::fmax(hi, r.hi);
  }
  svg::Plot plot(title, "t (s)", "joint position (rad)", {0, end_time(m)}, {lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo)},
                 720, 420);
  for (Eigen::Index j = 0; j < na && j < static_cast<Eigen::Index>(kColours.size()); ++j) {
    const std::string colour = kColours[j];
    if (!m.governed.t.empty()) {
      plot.line(m.governed.t, all[3 * j + 1], {.stroke = colour, .stroke_width = 0.8, .dash = "4 2"},
                joint(robot, j) + " set point (governed)");
      plot.line(m.governed.t, all[3 * j], {.stroke = colour, .stroke_width = 1.4}, joint(robot, j) + " (governed)");
    }
    plot.line(m.step.t, all[3 * j + 2], {.stroke = colour, .stroke_width = 0.8, .dash = "1 2"},
              joint(robot, j) + " (plain step)");
  }
  return plot.render();
}

void write_move_figures(const std::filesystem::path& folder, const RobotModel& robot, const MoveComparison& full,
                        const std::string& title) {
  const MoveComparison m{full.schedule, thinned(full.governed), thinned(full.step), full.step_check, full.planned};
  create_output_folder(folder, "figures folder");
  write_output_file(folder / "W.svg", lyapunov_figure(robot, m, title + ": W / level"), "figure");
  write_output_file(folder / "schedule.svg", schedule_figure(robot, m, title + ": set points and joints"), "figure");
  svg::write_csv(folder / "W.csv", {"t_governed", "W_over_level_governed", "t_step", "W_over_level_step"},
                 {m.governed.t, m.governed.w, m.step.t, m.step.w});
  std::vector<std::string> header{"t_governed"};
  std::vector<std::vector<double>> columns{m.governed.t};
  for (Eigen::Index j = 0; j < robot.n_active; ++j) {
    header.push_back(joint(robot, j) + "_set_point_governed");
    columns.push_back(component(m.governed.set_point, j));
    header.push_back(joint(robot, j) + "_governed");
    columns.push_back(component(m.governed.x_a, j));
  }
  header.push_back("t_step");
  columns.push_back(m.step.t);
  for (Eigen::Index j = 0; j < robot.n_active; ++j) {
    header.push_back(joint(robot, j) + "_step");
    columns.push_back(component(m.step.x_a, j));
  }
  svg::write_csv(folder / "schedule.csv", header, columns);
}

}  // namespace fbv
