// fbverify simulate GAINS: the paper's Table II experiment in MuJoCo (docs/simulation.md). The
// arm steps from rest to N targets spread over the active domain under the gains' PID
// controller; per move and on average over every active joint: RMS tracking error, settling
// time (2% band), overshoot, and the base's peak excursions and settling. With --planner mpc the
// PID tracks the model-predictive planner's trajectories (fbv/simulate/mpc_planner.hpp) instead
// of the steps, scored against the same targets.
// fbverify simulate GAINS --from-region N: the region-of-attraction cross-check instead: N
// initial states inside the region of `fbverify region`, each simulated; V (15) must not exceed
// its initial value and every trajectory must converge (fbv/simulate/region_check.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <cstdint>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/region/region_file.hpp"
#include "fbv/simulate/experiment.hpp"
#include "fbv/simulate/experiment_output.hpp"
#include "fbv/simulate/figures.hpp"
#include "fbv/simulate/from_region.hpp"
#include "fbv/simulate/region_check.hpp"

namespace fbv::cli {
namespace {

struct SimulateArgs {
  std::string gains, model, csv, svg, title;
  int targets = 36;
  double duration = 10, detune = 1, time_step = kDefaultTimeStep, sample_period = 0.01;
  std::uint64_t seed = 1;
  bool verbose = false, json = false, check_step = false;
  IntegralStart integral_start = IntegralStart::kAdaptiveZero;
  std::string planner = "none";
  MpcOptions mpc;
  std::vector<std::string> mpc_options_given;  // the --mpc-* options on the command line
  // --from-region
  int from_region = 0;
  std::string region_json;
  double level = 0;
  SearchArgs search{.time_limit = 30};  // when the region is computed here, as `fbverify region`
};

struct Run {
  std::vector<ScenarioResult> results;
  ExperimentSummary summary;
};

Run run(const RobotModel& robot, const MujocoModel& mujoco, const PidController& controller,
        const std::vector<Scenario>& scenarios, const SimulationOptions& options, int keep) {
  Run r;
  r.results = run_scenarios(robot, mujoco, controller, scenarios, options, keep);
  r.summary = summarize(robot, r.results);
  return r;
}

std::string number(double v, int precision) { return std::isnan(v) ? "-" : fmt::format("{:.{}f}", v, precision); }

std::string table_header(const RobotModel& robot) {
  std::string h = fmt::format("{:<10} {:>10} {:>13} {:>13}", "", "RMS error", "settling (s)", "overshoot (%)");
  for (int i = 0; i < robot.n_passive; ++i) h += fmt::format(" {:>12}", "peak |" + robot.coordinates[i].name + "|");
  return h;
}

std::string table_row(const std::string& label, double rms, double settling, double overshoot,
                      const Eigen::VectorXd& peaks) {
  std::string row = fmt::format("{:<10} {:>10} {:>13} {:>13}", label, number(rms, 4), number(settling, 3),
                                number(overshoot, 3));
  for (Eigen::Index i = 0; i < peaks.size(); ++i) row += fmt::format(" {:>12}", number(peaks[i], 4));
  return row;
}

void print_summary(const RobotModel& robot, const SimulateArgs& a, const PidController& controller,
                   const std::vector<Scenario>& scenarios, const Run& r) {
  const int np = robot.n_passive;
  std::cout << fmt::format("model {} ({} passive, {} active), gains {}: alpha {:g}, K_D x {:g}\n", robot.name, np,
                           robot.n_active, a.gains, controller.alpha, a.detune);
  std::cout << fmt::format("{} moves from rest at{}, base at equilibrium{}, a^(0) = 0\n", scenarios.size(),
                           coordinate_values(robot, scenarios.front().initial.x.tail(robot.n_active), np, 4),
                           coordinate_values(robot, scenarios.front().initial.x.head(np), 0, 4));
  std::cout << fmt::format("targets: Latin hypercube over the active domain (seed {}); RK4, step {:g} s, {:g} s\n",
                           a.seed, a.time_step, a.duration);
  if (a.planner == "mpc")
    std::cout << fmt::format("planner: model-predictive (63), W = {:g} I, R = {:g} I, horizon {:g} s, re-planned every {:g} s "
                             "from the measured base and the {} arm\n",
                             a.mpc.state_weight, a.mpc.acceleration_weight, a.mpc.horizon, a.mpc.replan_period,
                             a.mpc.arm_start == PlanStart::kReference ? "planned" : "measured");
  std::cout << "\n";
  std::cout << table_header(robot) << "\n";
  if (a.verbose)
    for (std::size_t k = 0; k < r.results.size(); ++k) {
      const auto& m = r.results[k];
      const MoveMeans means = move_means(m);
      std::cout << table_row(fmt::format("move {}", k + 1), means.rms_error, means.settling_time, means.overshoot_percent,
                             m.peak_passive)
                << "  target" << coordinate_values(robot, scenarios[k].target, np, 4) << (m.diverged ? "  DIVERGED" : "")
                << (m.left_domain ? "  (left D)" : "") << "\n";
    }
  const ExperimentSummary& s = r.summary;
  std::cout << table_row("average", s.rms_error, s.settling_time, s.overshoot_percent, s.mean_peak_passive) << "\n";
  std::cout << table_row("worst", std::nan(""), std::nan(""), std::nan(""), s.max_peak_passive) << "\n\n";
  std::cout << fmt::format("averages over {} joint responses ({} did not settle within {:g} s; the settling "
                           "average is over the others); RMS error in the joints' units (rad, m)\n",
                           s.responses, s.unsettled, a.duration);
  std::cout << fmt::format("moves that left the domain D: {}; diverged: {}\n", s.left_domain, s.diverged);
  std::cout << fmt::format("base settling (every passive coordinate within {:g} of x_p*): {} s on average over the "
                           "moves, {} did not settle\n",
                           kBaseSettlingBand, number(s.base_settling_time, 3), s.base_unsettled);
}

// The planner's options, checked together (each alone is checked by its validator).
std::optional<MpcOptions> planner_options(const SimulateArgs& a) {
  if (a.planner == "none") {
    if (!a.mpc_options_given.empty())
      throw InputError({a.mpc_options_given.front()}, "needs --planner mpc");
    return std::nullopt;
  }
  if (a.mpc.replan_period > a.mpc.horizon)
    throw InputError({"--mpc-replan-period"}, fmt::format("{:g} s is longer than the horizon {:g} s: the plan would "
                                                          "run out before the next one", a.mpc.replan_period, a.mpc.horizon));
  if (a.mpc.model_step > a.mpc.horizon)
    throw InputError({"--mpc-model-step"}, fmt::format("{:g} s is longer than the horizon {:g} s", a.mpc.model_step,
                                                       a.mpc.horizon));
  return a.mpc;
}

void write_figures(const RobotModel& robot, const SimulateArgs& a, const std::vector<Scenario>& scenarios,
                   const std::vector<ScenarioResult>& results) {
  const std::string what = a.title.empty() ? fmt::format("{}, K_D x {:g}", robot.name, a.detune) : a.title;
  write_output_file(a.svg + "-joints.svg", joint_error_figure(robot, scenarios, results, what + ": active joint errors"), "figure");
  write_output_file(a.svg + "-base.svg", base_angle_figure(robot, results, what + ": base angle errors"), "figure");
}

// Halving the step: the metrics must change by less than kStepConvergenceTolerance.
bool print_step_check(const RobotModel& robot, const SimulateArgs& a, const Run& coarse, const Run& fine,
                      nlohmann::json* json) {
  const std::vector<MetricChange> changes = metric_changes(robot, coarse.summary, fine.summary);
  if (json) {
    add_step_check_json(*json, changes);
  } else {
    std::cout << fmt::format("\nstep convergence: {:g} s against {:g} s (must change by < {:g}%)\n", a.time_step,
                             a.time_step / 2, 100 * kStepConvergenceTolerance);
    for (const auto& c : changes)
      std::cout << fmt::format("  {:<22} {:>12.6g} {:>12.6g}  change {:>9.4f}%  {}\n", c.name, c.coarse, c.fine,
                               100 * c.relative_change, c.converged() ? "ok" : "TOO LARGE");
  }
  return std::all_of(changes.begin(), changes.end(), [](const MetricChange& c) { return c.converged(); });
}

int simulate_command(const SimulateArgs& a) {
  const RobotModel robot = load_model(model_of_gains(a.gains, a.model));
  if (robot.n_active == 0) throw InputError({robot.model_file.string()}, "the model has no active joints to move");
  const Gains gains = load_gains(a.gains, robot);
  if (!a.csv.empty()) create_output_folder(a.csv, "--csv");
  if (!a.svg.empty()) require_output_folder_of(a.svg + "-joints.svg");
  const PidController controller = pid_controller(gains, Eigen::VectorXd::Zero(robot.n_active), a.detune);
  const std::vector<Scenario> scenarios = step_scenarios(robot, controller, a.targets, a.seed, a.integral_start);
  const MujocoModel mujoco(robot);
  SimulationOptions options;
  options.time_step = a.time_step;
  options.duration = a.duration;
  options.planner = planner_options(a);
  const bool keep = !a.csv.empty() || !a.svg.empty();
  const Run r = run(robot, mujoco, controller, scenarios, options,
                    keep ? std::max(1L, std::lround(a.sample_period / a.time_step)) : 0);
  if (!a.csv.empty()) write_move_csvs(robot, a.csv, scenarios, r.results);
  if (!a.svg.empty()) write_figures(robot, a, scenarios, r.results);
  bool ok = r.summary.diverged == 0;
  nlohmann::json j;
  if (a.json)
    j = experiment_json(robot, {a.gains, a.detune, a.time_step, a.duration, a.seed, options.planner}, controller,
                        scenarios, r.results, r.summary);
  else print_summary(robot, a, controller, scenarios, r);
  if (a.check_step) {
    SimulationOptions half = options;
    half.time_step /= 2;
    ok = print_step_check(robot, a, r, run(robot, mujoco, controller, scenarios, half, 0), a.json ? &j : nullptr) && ok;
  }
  if (a.json) std::cout << j.dump(2) << "\n";
  return ok ? exit_code::kSuccess : exit_code::kNotCertified;
}

// --from-region: the region sampled (both slices when computed), its level replaced by --level
// when given.
RegionResult region_of(const SimulateArgs& a) {
  return region_of_gains(a.region_json, a.gains, a.model, a.search, a.json, {Slice::kActiveRest, Slice::kPassiveRest});
}

std::string trajectory_line(const RobotModel& robot, std::size_t index, const RegionTrajectory& t) {
  const ClosedLoopState& s = t.sample.initial;
  std::string why;
  if (t.diverged) why += " DIVERGED";
  if (!t.lyapunov.ok) why += " V INCREASED";
  if (!t.converged && !t.diverged) why += " NOT CONVERGED";
  return fmt::format("  #{} ({}){}: x ={}, xdot ={}; V(0) = {:.9g}, max V(t > 0) = {:.9g} at t = {:.4g} s "
                     "(relative {:+.3g}); V(T) = {:.3g}, final ||x~|| = {:.3g}, ||xdot|| = {:.3g}",
                     index, to_string(t.sample.slice), why, coordinate_values(robot, s.x, 0, 4), coordinate_values(robot, s.xd, 0, 4),
                     t.lyapunov.initial, t.lyapunov.max_after_start, t.lyapunov.time_of_max,
                     t.lyapunov.relative_increase, t.lyapunov.final, t.final_position_error, t.final_velocity);
}

void print_region_header(const RegionResult& r, const SamplingRegion& s) {
  if (r.guaranteed)
    std::cout << fmt::format("region: GUARANTEED, sound level {:.6g} ({})\n", r.sound.level, r.gains);
  else
    std::cout << fmt::format("region: NOT GUARANTEED: {}\n", r.why_not);
  if (s.region.sound.level != r.sound.level)
    std::cout << fmt::format("sampling xi_sound + alpha/2 a~'K_I a~ < {:.6g} (--level){}\n", s.region.sound.level,
                             s.proven ? ", inside the proven region" : ": NOT a proven region");
}

int from_region_command(const SimulateArgs& a) {
  if (!a.mpc_options_given.empty())
    throw InputError({a.mpc_options_given.front()}, "the planner's options do not apply to --from-region");
  const RobotModel robot = load_model(model_of_gains(a.gains, a.model));
  if (robot.n_active == 0) throw InputError({robot.model_file.string()}, "the model has no active joints to move");
  const PidController controller = pid_controller(load_gains(a.gains, robot), arm_start(robot));
  FromRegionOptions options{.samples = a.from_region, .seed = a.seed, .level = a.level, .check = {}};
  options.check.simulation.time_step = a.time_step;
  options.check.simulation.duration = a.duration;
  const FromRegionCheck c =
      check_from_region(robot, controller, region_of(a), a.region_json.empty() ? a.gains : a.region_json, options);
  if (a.json) {
    std::cout << from_region_json(robot, a.gains, controller, c, options).dump(2) << "\n";
  } else if (!c.checked) {
    std::cout << fmt::format("region: NOT GUARANTEED: {}\nnothing sampled: there is no proven region to check; "
                             "--level C samples the sublevel set at C anyway (not a proven region)\n",
                             c.region.why_not);
  } else {
    const int np = robot.n_passive;
    const RegionCheckOptions& check = options.check;
    print_region_header(c.region, c.sampled);
    std::cout << fmt::format("model {}, gains {}: alpha {:g}; target{}, base equilibrium{}; a~(0) = 0 (a^ = K_I^-1 g_a(x_d))\n",
                             robot.name, a.gains, controller.alpha, coordinate_values(robot, c.target, np, 4),
                             coordinate_values(robot, c.base_equilibrium, 0, 4));
    std::cout << fmt::format("{} initial states (seed {}), RK4 step {:g} s, {:g} s each; V (15) must stay <= V(0) + {:g} |V(0)| "
                             "+ {:g}; converged: V(T) <= {:g} V(0) (V - V(x_d) throughout)\n\n",
                             c.trajectories.size(), a.seed, a.time_step, a.duration, check.lyapunov.relative,
                             check.lyapunov.absolute, check.convergence.fraction);
    std::cout << fmt::format("{:<13} {:>7} {:>9} {:>15} {:>20} {:>19} {:>12} {:>16}\n", "slice", "samples", "converged",
                             "counterexamples", "max (V(t)-V(0))/V(0)", "max step dV / V(0)", "max V(T)/V(0)",
                             "max final ||x~||");
    for (const SliceSummary& s : c.slices)
      std::cout << fmt::format("{:<13} {:>7} {:>9} {:>15} {:>20.3g} {:>19.3g} {:>12.3g} {:>16.3g}\n", to_string(s.slice),
                               s.samples, s.converged, s.counterexamples, s.max_relative_increase, s.max_step_increase,
                               s.max_final_fraction, s.max_final_position_error);
    if (!c.trajectories.empty())
      std::cout << "\nworst case (largest V(t > 0) relative to V(0)):\n"
                << trajectory_line(robot, c.worst, c.trajectories[c.worst]) << "\n";
    if (c.counterexamples.empty())
      std::cout << "no counterexample\n";
    else {
      std::cout << fmt::format("{} COUNTEREXAMPLE{} (initial states):\n", c.counterexamples.size(),
                               c.counterexamples.size() == 1 ? "" : "S");
      for (std::size_t k : c.counterexamples) std::cout << trajectory_line(robot, k, c.trajectories[k]) << "\n";
    }
  }
  if (!c.checked) return exit_code::kInconclusive;
  return c.counterexamples.empty() ? exit_code::kSuccess : exit_code::kNotCertified;
}

}  // namespace

void register_simulate(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("simulate",
                                 "step the arm to N targets in MuJoCo under the gains' PID controller and report "
                                 "the paper's Table II metrics");
  static SimulateArgs args;
  cmd->add_option("gains", args.gains, "gains file (fbverify or ROS control YAML; needs alpha)")->required();
  cmd->add_option("--model", args.model, "model file (default: the gains file's `model:`)");
  cmd->add_option("--targets", args.targets, "number of target configurations (default 36)")
      ->check(whole_number(1, std::numeric_limits<int>::max(), "target configurations"));
  cmd->add_option("--duration", args.duration, "simulated seconds per move (default 10)")
      ->check(positive_number("simulated seconds per move"));
  cmd->add_option("--detune", args.detune, "scale K_D by this factor (the paper's \"not tuned\": 0.074)")
      ->check(non_negative_number("a factor on K_D"));
  cmd->add_option("--time-step", args.time_step, "RK4 step, s (default 0.0002)")->check(positive_number("the RK4 step, s"));
  cmd->add_option("--seed", args.seed, "seed of the targets (default 1)")
      ->check(whole_number(0, std::numeric_limits<std::uint64_t>::max(), "a seed"));
  cmd->add_option("--csv", args.csv, "write one CSV per move (time series) into this folder");
  cmd->add_option("--svg", args.svg, "write Fig. 6-style plots PREFIX-joints.svg and PREFIX-base.svg");
  cmd->add_option("--title", args.title, "title of the plots (default: model name and K_D factor)");
  cmd->add_option("--sample-period", args.sample_period, "time between the CSV rows and plot points, s (default 0.01)")
      ->check(positive_number("seconds between samples"));
  cmd->add_option("--integral-start", args.integral_start,
                  "a_hat: a^(0) = 0, the paper's (default); pid: the PID integral (6) starts at 0")
      ->transform(CLI::CheckedTransformer(std::map<std::string, IntegralStart>{
          {"a_hat", IntegralStart::kAdaptiveZero}, {"pid", IntegralStart::kPidZero}}));
  cmd->add_option("--planner", args.planner,
                  "none: the PID receives the steps (default); mpc: the paper's model-predictive planner (63) "
                  "feeds it desired trajectories")
      ->check(CLI::IsMember({"none", "mpc"}));
  // Each --mpc-* option records that it was given: they need --planner mpc.
  const auto mpc_option = [&](const std::string& name, auto& value, const std::string& help) {
    return cmd->add_option(name, value, help)->each([name](const std::string&) { args.mpc_options_given.push_back(name); });
  };
  mpc_option("--mpc-state-weight", args.mpc.state_weight, "W = this x I on the positions (default 0.01, the paper's)")
      ->check(non_negative_number("a weight"));
  mpc_option("--mpc-accel-weight", args.mpc.acceleration_weight,
             "R = this x I on the active accelerations (default 3, the paper's)")
      ->check(non_negative_number("a weight"));
  mpc_option("--mpc-horizon", args.mpc.horizon, "t_end: the plan's horizon, s (default 0.2, the paper's)")
      ->check(positive_number("the horizon, s"));
  mpc_option("--mpc-replan-period", args.mpc.replan_period,
             "re-plan every this many s (default 0.05; <= the horizon)")
      ->check(positive_number("seconds between plans"));
  mpc_option("--mpc-arm-start", args.mpc.arm_start,
             "where a re-plan starts the arm: reference, where the last plan has it (default); measured, its "
             "measured state (the base always starts measured)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, PlanStart>{{"reference", PlanStart::kReference}, {"measured", PlanStart::kMeasured}}));
  mpc_option("--mpc-shape-terms", args.mpc.shape_terms,
             "free polynomial coefficients per active joint of a plan (default 2: the general quintic)")
      ->check(whole_number(1, 8, "shape coefficients"));
  mpc_option("--mpc-model-step", args.mpc.model_step, "RK4 step of the planner's simplified model, s (default 0.01)")
      ->check(positive_number("the simplified model's step, s"));
  mpc_option("--mpc-arrival-tolerance", args.mpc.arrival_tolerance,
             "stop re-planning once every joint is this close to its target and this slow (default 0.001)")
      ->check(positive_number("a tolerance"));
  mpc_option("--mpc-max-iterations", args.mpc.max_iterations, "Levenberg-Marquardt iterations per plan (default 50)")
      ->check(whole_number(1, std::numeric_limits<int>::max(), "iterations"));
  cmd->add_flag("--verbose", args.verbose, "one row per move");
  cmd->add_flag("--json", args.json, "JSON output (per move and summary)");
  cmd->add_flag("--check-step", args.check_step, "rerun at half the step; fail if a metric changes by >= 1%");
  auto* from_region = cmd->add_option("--from-region", args.from_region,
                                      "instead: simulate N initial states sampled in the region of `fbverify region` "
                                      "and check V (15) and convergence along each")
                          ->check(whole_number(1, std::numeric_limits<int>::max(), "initial states"));
  cmd->add_option("--region-json", args.region_json, "with --from-region: the region.json of `fbverify region --out` "
                                                     "(default: computed here)")
      ->needs(from_region);
  cmd->add_option("--level", args.level, "with --from-region: sample the sublevel set at this level instead "
                                         "(NOT a proven region above the sound level)")
      ->check(positive_number("a level of V"))
      ->needs(from_region);
  add_search_options(cmd, args.search);  // when --from-region computes the region
  for (const char* other : {"--targets", "--detune", "--csv", "--svg", "--check-step", "--integral-start", "--verbose",
                            "--planner"})
    from_region->excludes(other);
  cmd->callback([&runner] {
    runner = [] { return guarded([] { return args.from_region > 0 ? from_region_command(args) : simulate_command(args); }); };
  });
}

}  // namespace fbv::cli
