#include "fbv/simulate/experiment_output.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fbv/io/output_file.hpp"

namespace fbv {
namespace {

nlohmann::json optional_number(double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); }

nlohmann::json planner_json(const std::optional<MpcOptions>& planner) {
  if (!planner) return "none";
  return {{"kind", "mpc"},
          {"state_weight", planner->state_weight},
          {"acceleration_weight", planner->acceleration_weight},
          {"horizon", planner->horizon},
          {"replan_period", planner->replan_period},
          {"shape_terms", planner->shape_terms},
          {"model_step", planner->model_step},
          {"arrival_tolerance", planner->arrival_tolerance},
          {"max_iterations", planner->max_iterations},
          {"arm_start", planner->arm_start == PlanStart::kReference ? "reference" : "measured"}};
}

nlohmann::json summary_json(const RobotModel& robot, const ExperimentSummary& s) {
  nlohmann::json j = {{"rms_error", s.rms_error},
                      {"settling_time", optional_number(s.settling_time)},
                      {"overshoot_percent", s.overshoot_percent},
                      {"responses", s.responses},
                      {"unsettled", s.unsettled},
                      {"left_domain", s.left_domain},
                      {"diverged", s.diverged},
                      {"base_settling_time", optional_number(s.base_settling_time)},
                      {"base_unsettled", s.base_unsettled}};
  for (int i = 0; i < robot.n_passive; ++i) {
    j["mean_peak_passive"][robot.coordinates[i].name] = s.mean_peak_passive[i];
    j["max_peak_passive"][robot.coordinates[i].name] = s.max_peak_passive[i];
  }
  return j;
}

}  // namespace

void add_step_check_json(nlohmann::json& j, const std::vector<MetricChange>& changes) {
  bool converged = true;
  for (const auto& c : changes) {
    converged = converged && c.converged();
    j["step_check"].push_back({{"metric", c.name},
                               {"coarse", c.coarse},
                               {"fine", c.fine},
                               {"relative_change", c.relative_change},
                               {"ok", c.converged()}});
  }
  j["step_check_passed"] = converged;
}

nlohmann::json experiment_json(const RobotModel& robot, const ExperimentSettings& settings, const PidController& controller,
                               const std::vector<Scenario>& scenarios, const std::vector<ScenarioResult>& results,
                               const ExperimentSummary& summary) {
  const int np = robot.n_passive;
  nlohmann::json j;
  j["model"] = robot.model_file.string();
  j["gains"] = settings.gains_file;
  j["alpha"] = controller.alpha;
  j["kd_factor"] = settings.kd_factor;
  j["time_step"] = settings.time_step;
  j["duration"] = settings.duration;
  j["seed"] = settings.seed;
  j["integrator"] = "RK4";
  j["planner"] = planner_json(settings.planner);
  j["summary"] = summary_json(robot, summary);
  j["moves"] = nlohmann::json::array();
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& m = results[k];
    nlohmann::json move = {{"diverged", m.diverged},
                           {"left_domain", m.left_domain},
                           {"base_settling_time", m.base_settling_time ? nlohmann::json(*m.base_settling_time) : nlohmann::json()}};
    for (int i = 0; i < robot.nq(); ++i) move["start"][robot.coordinates[i].name] = scenarios[k].initial.x[i];
    for (int i = 0; i < np; ++i) {
      move["passive_equilibrium"][robot.coordinates[i].name] = m.passive_equilibrium[i];
      move["peak_passive"][robot.coordinates[i].name] = m.peak_passive[i];
    }
    for (std::size_t q = 0; q < m.joints.size(); ++q) {
      const auto& joint = m.joints[q];
      move["joints"][robot.coordinates[np + q].name] = {
          {"target", scenarios[k].target[q]},
          {"rms_error", joint.rms_error},
          {"settling_time", joint.settling_time ? nlohmann::json(*joint.settling_time) : nlohmann::json()},
          {"overshoot_percent", joint.overshoot_percent}};
    }
    j["moves"].push_back(move);
  }
  return j;
}

void write_move_csvs(const RobotModel& robot, const std::filesystem::path& folder, const std::vector<Scenario>& scenarios,
                     const std::vector<ScenarioResult>& results) {
  const int np = robot.n_passive, n = robot.nq();
  for (std::size_t k = 0; k < results.size(); ++k) {
    std::string out = "t";
    for (const auto& c : robot.coordinates) out += "," + c.name;
    for (const auto& c : robot.coordinates) out += "," + c.name + "_error";
    for (int j = 0; j < robot.n_active; ++j) out += ",a_hat_" + robot.coordinates[np + j].name;
    out += "\n";
    Eigen::VectorXd reference(n);
    reference << results[k].passive_equilibrium, scenarios[k].target;
    for (const auto& s : results[k].trajectory) {
      out += fmt::format("{:.6f}", s.t);
      for (int i = 0; i < n; ++i) out += fmt::format(",{:.9g}", s.x[i]);
      for (int i = 0; i < n; ++i) out += fmt::format(",{:.9g}", s.x[i] - reference[i]);
      for (int j = 0; j < robot.n_active; ++j) out += fmt::format(",{:.9g}", s.a_hat[j]);
      out += "\n";
    }
    write_output_file(folder / fmt::format("move-{:02d}.csv", k + 1), out, "CSV file");
  }
}

}  // namespace fbv
