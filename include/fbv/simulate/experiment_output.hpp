// What `fbverify simulate GAINS` writes of the step experiment (experiment.hpp): its JSON (keys
// model, gains, alpha, kd_factor, time_step, duration, seed, integrator, planner, summary, moves) and one
// CSV per move. The files go through write_output_file: InputError naming the path on failure.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fbv/simulate/experiment.hpp"

namespace fbv {

// The run's settings as the JSON records them. `summary` is Table II's row (settling_time null
// when no response settled).
// `planner` is "none" or the MpcOptions.
struct ExperimentSettings {
  std::string gains_file;
  double kd_factor = 1, time_step = 0, duration = 0;
  std::uint64_t seed = 1;
  std::optional<MpcOptions> planner;
};

nlohmann::json experiment_json(const RobotModel& robot, const ExperimentSettings& settings, const PidController& controller,
                               const std::vector<Scenario>& scenarios, const std::vector<ScenarioResult>& results,
                               const ExperimentSummary& summary);

// The step convergence check (--check-step): `step_check`, one entry per metric, and
// `step_check_passed`, added to `j`.
void add_step_check_json(nlohmann::json& j, const std::vector<MetricChange>& changes);

// `folder`/move-NN.csv, one row per kept state: t, every coordinate, its error (active: x - x_d;
// passive: x - x_p* at the target) and a^ per active joint.
void write_move_csvs(const RobotModel& robot, const std::filesystem::path& folder, const std::vector<Scenario>& scenarios,
                     const std::vector<ScenarioResult>& results);

}  // namespace fbv
