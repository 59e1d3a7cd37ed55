// fbverify simulate GAINS: the paper's Table II experiment in MuJoCo (docs/simulation.md). The
// arm steps from rest to N targets spread over the active domain under the gains' PID
// controller; per move and on average over every active joint: RMS tracking error, settling
// time (2% band), overshoot, and the base's peak excursions.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/simulate/experiment.hpp"
#include "fbv/simulate/figures.hpp"

namespace fbv::cli {
namespace {

struct SimulateArgs {
  std::string gains, model, csv, svg, title;
  int targets = 36;
  double duration = 10, detune = 1, time_step = kDefaultTimeStep, sample_period = 0.01;
  std::uint64_t seed = 1;
  bool verbose = false, json = false, check_step = false;
  IntegralStart integral_start = IntegralStart::kAdaptiveZero;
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

double mean_of(const std::vector<StepResponse>& joints, double StepResponse::*field) {
  double sum = 0;
  for (const auto& j : joints) sum += j.*field;
  return joints.empty() ? std::nan("") : sum / joints.size();
}

// Mean settling time of a move's joints; NaN if one of them did not settle.
double mean_settling(const std::vector<StepResponse>& joints) {
  double sum = 0;
  for (const auto& j : joints) {
    if (!j.settling_time) return std::nan("");
    sum += *j.settling_time;
  }
  return joints.empty() ? std::nan("") : sum / joints.size();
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

std::string joint_values(const RobotModel& robot, const Eigen::VectorXd& x, int first) {
  std::string s;
  for (Eigen::Index i = 0; i < x.size(); ++i) s += fmt::format(" {}={:.4g}", robot.coordinates[first + i].name, x[i]);
  return s;
}

void print_summary(const RobotModel& robot, const SimulateArgs& a, const PidController& controller,
                   const std::vector<Scenario>& scenarios, const Run& r) {
  const int np = robot.n_passive;
  std::cout << fmt::format("model {} ({} passive, {} active), gains {}: alpha {:g}, K_D x {:g}\n", robot.name, np,
                           robot.n_active, a.gains, controller.alpha, a.detune);
  std::cout << fmt::format("{} moves from rest at{}, base at equilibrium{}, a^(0) = 0\n", scenarios.size(),
                           joint_values(robot, scenarios.front().initial.x.tail(robot.n_active), np),
                           joint_values(robot, scenarios.front().initial.x.head(np), 0));
  std::cout << fmt::format("targets: Latin hypercube over the active domain (seed {}); RK4, step {:g} s, {:g} s\n\n",
                           a.seed, a.time_step, a.duration);
  std::cout << table_header(robot) << "\n";
  if (a.verbose)
    for (std::size_t k = 0; k < r.results.size(); ++k) {
      const auto& m = r.results[k];
      std::cout << table_row(fmt::format("move {}", k + 1), mean_of(m.joints, &StepResponse::rms_error),
                             mean_settling(m.joints), mean_of(m.joints, &StepResponse::overshoot_percent),
                             m.peak_passive)
                << "  target" << joint_values(robot, scenarios[k].target, np) << (m.diverged ? "  DIVERGED" : "")
                << (m.left_domain ? "  (left D)" : "") << "\n";
    }
  const ExperimentSummary& s = r.summary;
  std::cout << table_row("average", s.rms_error, s.settling_time, s.overshoot_percent, s.mean_peak_passive) << "\n";
  std::cout << table_row("worst", std::nan(""), std::nan(""), std::nan(""), s.max_peak_passive) << "\n\n";
  std::cout << fmt::format("averages over {} joint responses ({} did not settle within {:g} s; the settling "
                           "average is over the others); RMS error in the joints' units (rad, m)\n",
                           s.responses, s.unsettled, a.duration);
  std::cout << fmt::format("moves that left the domain D: {}; diverged: {}\n", s.left_domain, s.diverged);
}

nlohmann::json summary_json(const RobotModel& robot, const ExperimentSummary& s) {
  nlohmann::json j = {{"rms_error", s.rms_error},
                      {"settling_time", std::isnan(s.settling_time) ? nlohmann::json() : nlohmann::json(s.settling_time)},
                      {"overshoot_percent", s.overshoot_percent},
                      {"responses", s.responses},
                      {"unsettled", s.unsettled},
                      {"left_domain", s.left_domain},
                      {"diverged", s.diverged}};
  for (int i = 0; i < robot.n_passive; ++i) {
    j["mean_peak_passive"][robot.coordinates[i].name] = s.mean_peak_passive[i];
    j["max_peak_passive"][robot.coordinates[i].name] = s.max_peak_passive[i];
  }
  return j;
}

nlohmann::json result_json(const RobotModel& robot, const SimulateArgs& a, const PidController& controller,
                           const std::vector<Scenario>& scenarios, const Run& r) {
  const int np = robot.n_passive;
  nlohmann::json j;
  j["model"] = robot.model_file.string();
  j["gains"] = a.gains;
  j["alpha"] = controller.alpha;
  j["kd_factor"] = a.detune;
  j["time_step"] = a.time_step;
  j["duration"] = a.duration;
  j["seed"] = a.seed;
  j["integrator"] = "RK4";
  j["summary"] = summary_json(robot, r.summary);
  j["moves"] = nlohmann::json::array();
  for (std::size_t k = 0; k < r.results.size(); ++k) {
    const auto& m = r.results[k];
    nlohmann::json move = {{"diverged", m.diverged}, {"left_domain", m.left_domain}};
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

// One file per move (every --sample-period): t, then every coordinate, its error (active: x - x_d; passive: x - x_p* at
// the target) and a^ per active joint.
void write_csv(const RobotModel& robot, const std::filesystem::path& dir, const std::vector<Scenario>& scenarios,
               const std::vector<ScenarioResult>& results) {
  const int np = robot.n_passive, n = robot.nq();
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto file = dir / fmt::format("move-{:02d}.csv", k + 1);
    std::ofstream out(file);
    out << "t";
    for (const auto& c : robot.coordinates) out << "," << c.name;
    for (const auto& c : robot.coordinates) out << "," << c.name << "_error";
    for (int j = 0; j < robot.n_active; ++j) out << ",a_hat_" << robot.coordinates[np + j].name;
    out << "\n";
    Eigen::VectorXd reference(n);
    reference << results[k].passive_equilibrium, scenarios[k].target;
    for (const auto& s : results[k].trajectory) {
      out << fmt::format("{:.6f}", s.t);
      for (int i = 0; i < n; ++i) out << fmt::format(",{:.9g}", s.x[i]);
      for (int i = 0; i < n; ++i) out << fmt::format(",{:.9g}", s.x[i] - reference[i]);
      for (int j = 0; j < robot.n_active; ++j) out << fmt::format(",{:.9g}", s.a_hat[j]);
      out << "\n";
    }
    if (!out.flush()) throw InputError({file.string()}, "cannot write: check the --csv folder is writable");
  }
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out.flush()) throw InputError({file.string()}, "cannot write: check the --svg folder exists and is writable");
}

void write_figures(const RobotModel& robot, const SimulateArgs& a, const std::vector<Scenario>& scenarios,
                   const std::vector<ScenarioResult>& results) {
  const std::string what = a.title.empty() ? fmt::format("{}, K_D x {:g}", robot.name, a.detune) : a.title;
  write_text(a.svg + "-joints.svg", joint_error_figure(robot, scenarios, results, what + ": active joint errors"));
  write_text(a.svg + "-base.svg", base_angle_figure(robot, results, what + ": base angle errors"));
}

// Halving the step: the metrics must change by less than kStepConvergenceTolerance.
bool print_step_check(const RobotModel& robot, const SimulateArgs& a, const Run& coarse, const Run& fine,
                      nlohmann::json* json) {
  bool converged = true;
  if (!json)
    std::cout << fmt::format("\nstep convergence: {:g} s against {:g} s (must change by < {:g}%)\n", a.time_step,
                             a.time_step / 2, 100 * kStepConvergenceTolerance);
  for (const auto& c : metric_changes(robot, coarse.summary, fine.summary)) {
    const bool ok = c.relative_change < kStepConvergenceTolerance;
    converged = converged && ok;
    if (json)
      (*json)["step_check"].push_back(
          {{"metric", c.name}, {"coarse", c.coarse}, {"fine", c.fine}, {"relative_change", c.relative_change}, {"ok", ok}});
    else
      std::cout << fmt::format("  {:<22} {:>12.6g} {:>12.6g}  change {:>9.4f}%  {}\n", c.name, c.coarse, c.fine,
                               100 * c.relative_change, ok ? "ok" : "TOO LARGE");
  }
  if (json) (*json)["step_check_passed"] = converged;
  return converged;
}

int simulate_command(const SimulateArgs& a) {
  const RobotModel robot = load_robot_model(model_of_gains(a.gains, a.model));
  if (robot.n_active == 0) throw InputError({robot.model_file.string()}, "the model has no active joints to move");
  const Gains gains = load_gains(a.gains, robot);
  const PidController controller = pid_controller(gains, Eigen::VectorXd::Zero(robot.n_active), a.detune);
  const std::vector<Scenario> scenarios = step_scenarios(robot, controller, a.targets, a.seed, a.integral_start);
  const MujocoModel mujoco(robot);
  SimulationOptions options;
  options.time_step = a.time_step;
  options.duration = a.duration;
  const bool keep = !a.csv.empty() || !a.svg.empty();
  const Run r = run(robot, mujoco, controller, scenarios, options,
                    keep ? std::max(1L, std::lround(a.sample_period / a.time_step)) : 0);
  if (!a.csv.empty()) write_csv(robot, a.csv, scenarios, r.results);
  if (!a.svg.empty()) write_figures(robot, a, scenarios, r.results);
  bool ok = r.summary.diverged == 0;
  nlohmann::json j;
  if (a.json) j = result_json(robot, a, controller, scenarios, r);
  else print_summary(robot, a, controller, scenarios, r);
  if (a.check_step) {
    SimulationOptions half = options;
    half.time_step /= 2;
    ok = print_step_check(robot, a, r, run(robot, mujoco, controller, scenarios, half, 0), a.json ? &j : nullptr) && ok;
  }
  if (a.json) std::cout << j.dump(2) << "\n";
  return ok ? exit_code::kSuccess : exit_code::kNotCertified;
}

}  // namespace

void register_simulate(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("simulate",
                                 "step the arm to N targets in MuJoCo under the gains' PID controller and report "
                                 "the paper's Table II metrics");
  static SimulateArgs args;
  cmd->add_option("gains", args.gains, "gains file (fbverify or ROS control YAML; needs alpha)")->required();
  cmd->add_option("--model", args.model, "model file (default: the gains file's `model:`)");
  cmd->add_option("--targets", args.targets, "number of target configurations (default 36)")->check(CLI::PositiveNumber);
  cmd->add_option("--duration", args.duration, "simulated seconds per move (default 10)")->check(CLI::PositiveNumber);
  cmd->add_option("--detune", args.detune, "scale K_D by this factor (the paper's \"not tuned\": 0.074)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--time-step", args.time_step, "RK4 step, s (default 0.0002)")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args.seed, "seed of the targets (default 1)");
  cmd->add_option("--csv", args.csv, "write one CSV per move (time series) into this folder");
  cmd->add_option("--svg", args.svg, "write Fig. 6-style plots PREFIX-joints.svg and PREFIX-base.svg");
  cmd->add_option("--title", args.title, "title of the plots (default: model name and K_D factor)");
  cmd->add_option("--sample-period", args.sample_period, "time between the CSV rows and plot points, s (default 0.01)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--integral-start", args.integral_start,
                  "a_hat: a^(0) = 0, the paper's (default); pid: the PID integral (6) starts at 0")
      ->transform(CLI::CheckedTransformer(std::map<std::string, IntegralStart>{
          {"a_hat", IntegralStart::kAdaptiveZero}, {"pid", IntegralStart::kPidZero}}));
  cmd->add_flag("--verbose", args.verbose, "one row per move");
  cmd->add_flag("--json", args.json, "JSON output (per move and summary)");
  cmd->add_flag("--check-step", args.check_step, "rerun at half the step; fail if a metric changes by >= 1%");
  cmd->callback([&runner] { runner = [] { return guarded([] { return simulate_command(args); }); }; });
}

}  // namespace fbv::cli
