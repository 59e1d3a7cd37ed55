#include "fbv/govern/schedule_file.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fbv/io/input_error.hpp"
#include "fbv/io/output_file.hpp"

namespace fbv {
namespace {

nlohmann::json duration_json(double t) {
  // ROS durations: whole seconds and nanoseconds in [0, 1e9); rounded to the nanosecond.
  const auto ns = static_cast<long long>(std::llround(t * 1e9));
  return {{"sec", ns / 1'000'000'000}, {"nanosec", ns % 1'000'000'000}};
}

std::vector<double> values(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

nlohmann::json schedule_json(const RobotModel& robot, const ReferenceGovernor& governor, const GovernedSchedule& s,
                             const ScheduleSource& source) {
  nlohmann::json names = nlohmann::json::array();
  for (int j = 0; j < robot.n_active; ++j) names.push_back(robot.coordinates[robot.n_passive + j].name);
  nlohmann::json points = nlohmann::json::array(), proofs = nlohmann::json::array();
  const double t0 = s.set_points.empty() ? 0.0 : s.set_points.front().t;
  for (const GovernedSetPoint& p : s.set_points) {
    points.push_back({{"positions", values(p.set_point)},
                      {"velocities", std::vector<double>(robot.n_active, 0.0)},
                      {"time_from_start", duration_json(p.t - t0)}});
    proofs.push_back({{"t", p.t - t0}, {"fraction", p.fraction}, {"W_upper_bound", p.bound}});
  }
  const RegionResult& r = governor.region();
  nlohmann::json meta = {{"model", source.model},
                         {"gains", source.gains},
                         {"region", source.region},
                         {"level", r.sound.level},
                         {"reached", s.reached()},
                         {"hold", "each set point holds until the next point's time (zero-order hold)"},
                         {"points", proofs}};
  if (!s.reached()) meta["refused"] = s.refused;
  if (std::isfinite(s.time_reached)) meta["time_reached"] = s.time_reached - t0;
  return {{"joint_names", names}, {"points", points}, {"fbverify", meta}};
}

std::string schedule_csv(const RobotModel& robot, const GovernedSchedule& s) {
  std::string out = "t";
  for (int j = 0; j < robot.n_active; ++j) out += "," + robot.coordinates[robot.n_passive + j].name;
  out += ",fraction,W_upper_bound\n";
  const double t0 = s.set_points.empty() ? 0.0 : s.set_points.front().t;
  for (const GovernedSetPoint& p : s.set_points) {
    out += fmt::format("{:.17g}", p.t - t0);
    for (Eigen::Index j = 0; j < p.set_point.size(); ++j) out += fmt::format(",{:.17g}", p.set_point[j]);
    out += fmt::format(",{:.17g},{:.17g}\n", p.fraction, p.bound);
  }
  return out;
}

void require_schedule_file(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext != ".json" && ext != ".csv")
    throw InputError({file.string()}, "--out: the schedule is written as .json (JointTrajectory-shaped) or .csv; "
                                      "name the file with one of these extensions");
  require_output_folder_of(file);
}

void write_schedule_file(const std::filesystem::path& file, const RobotModel& robot, const ReferenceGovernor& governor,
                         const GovernedSchedule& s, const ScheduleSource& source) {
  require_schedule_file(file);
  if (file.extension() == ".json")
    write_output_file(file, schedule_json(robot, governor, s, source).dump(2) + "\n", "schedule");
  else
    write_output_file(file, schedule_csv(robot, s), "schedule");
}

}  // namespace fbv
