#include "fbv/simulate/from_region.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "fbv/io/input_error.hpp"
#include "fbv/simulate/mujoco_model.hpp"

namespace fbv {
namespace {

SliceSummary summarize_slice(const std::vector<RegionTrajectory>& trajectories, Slice slice) {
  SliceSummary s;
  s.slice = slice;
  s.max_relative_increase = s.max_step_increase = -std::numeric_limits<double>::infinity();
  for (const auto& t : trajectories) {
    if (t.sample.slice != slice) continue;
    ++s.samples;
    s.converged += t.converged;
    s.counterexamples += t.counterexample();
    s.max_relative_increase = std::fmax(s.max_relative_increase, t.lyapunov.relative_increase);
    s.max_step_increase = std::fmax(s.max_step_increase, t.lyapunov.max_step_increase);
    s.max_final_fraction = std::fmax(s.max_final_fraction, t.lyapunov.final / t.lyapunov.initial);
    s.max_final_position_error = std::fmax(s.max_final_position_error, t.final_position_error);
    s.max_final_velocity = std::fmax(s.max_final_velocity, t.final_velocity);
  }
  return s;
}

// The trajectory that came closest to violating V(t) <= V(0) (a NaN increase counts as worst).
std::size_t worst_of(const std::vector<RegionTrajectory>& trajectories) {
  std::size_t worst = 0;
  for (std::size_t k = 0; k < trajectories.size(); ++k)
    if (!(trajectories[k].lyapunov.relative_increase <= trajectories[worst].lyapunov.relative_increase)) worst = k;
  return worst;
}

nlohmann::json coordinates_json(const RobotModel& robot, const Eigen::VectorXd& v, int first) {
  nlohmann::json j;
  for (Eigen::Index i = 0; i < v.size(); ++i) j[robot.coordinates[first + i].name] = v[i];
  return j;
}

nlohmann::json region_summary_json(const RegionResult& r, const SamplingRegion& s) {
  nlohmann::json j = {{"model", r.model}, {"gains", r.gains}, {"guaranteed", r.guaranteed}, {"sound_level", r.sound.level},
                      {"sampled_level", s.region.sound.level}, {"proven", s.proven}};
  if (!r.guaranteed) j["why_not"] = r.why_not;
  return j;
}

nlohmann::json trajectory_json(const RobotModel& robot, std::size_t index, const RegionTrajectory& t) {
  const ClosedLoopState& s = t.sample.initial;
  return {{"index", index},
          {"slice", to_string(t.sample.slice)},
          {"x", coordinates_json(robot, s.x, 0)},
          {"x_dot", coordinates_json(robot, s.xd, 0)},
          {"a_hat", coordinates_json(robot, s.a_hat, robot.n_passive)},
          {"V0", t.lyapunov.initial},
          {"V_final", t.lyapunov.final},
          {"max_step_increase", t.lyapunov.max_step_increase},
          {"V_max_after_start", t.lyapunov.max_after_start},
          {"time_of_max", t.lyapunov.time_of_max},
          {"relative_increase", t.lyapunov.relative_increase},
          {"V_ok", t.lyapunov.ok},
          {"final_position_error", t.final_position_error},
          {"final_velocity", t.final_velocity},
          {"converged", t.converged},
          {"diverged", t.diverged}};
}

}  // namespace

FromRegionCheck check_from_region(const RobotModel& robot, const PidController& controller,
                                  const RegionResult& region, const std::string& region_source,
                                  const FromRegionOptions& options) {
  if (std::fabs(region.xi_sound.alpha - controller.alpha) > 1e-9 * controller.alpha)
    throw InputError({region_source}, fmt::format("the region is for alpha {:g}, the gains have {:g}: compute the region "
                                                  "for these gains",
                                                  region.xi_sound.alpha, controller.alpha));
  FromRegionCheck c;
  c.region = region;
  c.sampled = sampling_region(region, options.level);
  c.checked = c.sampled.proven || options.level > 0;
  if (!c.checked) return c;
  const LyapunovFunction v(robot, controller);
  c.target = controller.target;
  c.base_equilibrium = v.equilibrium().head(robot.n_passive);
  const std::vector<RegionSample> samples = sample_region(robot, c.sampled, v, options.samples, options.seed);
  const MujocoModel mujoco(robot);
  c.trajectories = check_region_samples(robot, mujoco, controller, v, samples, options.check);
  c.slices = {summarize_slice(c.trajectories, Slice::kActiveRest), summarize_slice(c.trajectories, Slice::kPassiveRest)};
  c.worst = worst_of(c.trajectories);
  for (std::size_t k = 0; k < c.trajectories.size(); ++k)
    if (c.trajectories[k].counterexample()) c.counterexamples.push_back(k);
  return c;
}

nlohmann::json from_region_json(const RobotModel& robot, const std::string& gains_file, const PidController& controller,
                                const FromRegionCheck& c, const FromRegionOptions& options) {
  nlohmann::json j = {{"model", robot.model_file.string()}, {"gains", gains_file}, {"alpha", controller.alpha},
                      {"region", region_summary_json(c.region, c.sampled)}};
  j["checked"] = c.checked;
  if (!c.checked) return j;
  const RegionCheckOptions& check = options.check;
  j["target"] = coordinates_json(robot, c.target, robot.n_passive);
  j["base_equilibrium"] = coordinates_json(robot, c.base_equilibrium, 0);
  j["samples"] = c.trajectories.size();
  j["seed"] = options.seed;
  j["duration"] = check.simulation.duration;
  j["time_step"] = check.simulation.time_step;
  j["tolerance"] = {{"V_relative", check.lyapunov.relative}, {"V_absolute", check.lyapunov.absolute},
                    {"converged_V_fraction", check.convergence.fraction}};
  for (const SliceSummary& s : c.slices)
    j["slices"].push_back({{"slice", to_string(s.slice)}, {"samples", s.samples}, {"converged", s.converged},
                           {"counterexamples", s.counterexamples}, {"max_relative_increase", s.max_relative_increase},
                           {"max_step_increase", s.max_step_increase}, {"max_final_V_fraction", s.max_final_fraction},
                           {"max_final_position_error", s.max_final_position_error},
                           {"max_final_velocity", s.max_final_velocity}});
  if (!c.trajectories.empty()) j["worst"] = trajectory_json(robot, c.worst, c.trajectories[c.worst]);
  j["counterexamples"] = nlohmann::json::array();
  for (std::size_t k : c.counterexamples) j["counterexamples"].push_back(trajectory_json(robot, k, c.trajectories[k]));
  return j;
}

}  // namespace fbv
