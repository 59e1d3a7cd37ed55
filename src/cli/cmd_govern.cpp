// fbverify govern GAINS --to Q: the reference governor (fbv/govern/reference_governor.hpp,
// docs/planning.md). A set-point schedule from the arm at rest at --from to --to along which
// the closed loop provably stays in the region of `fbverify region`, written with --out as a
// JointTrajectory-shaped JSON or a CSV. --cross-check N instead replays the governor's
// schedules to N random targets in MuJoCo with V checked at every step, beside the plain steps.
#include <fmt/format.h>

#include <iostream>
#include <limits>
#include <sstream>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/govern/cross_check.hpp"
#include "fbv/govern/move_figures.hpp"
#include "fbv/govern/schedule_file.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/simulate/experiment.hpp"
#include "fbv/simulate/mujoco_model.hpp"

namespace fbv::cli {
namespace {

struct GovernArgs {
  std::string gains, model, region_json, from, to, out, figures;
  double replay_step = kDefaultTimeStep;
  bool json = false;
  GovernorOptions governor;
  int cross_check = 0;
  std::string planner = "none";
  std::uint64_t seed = 1;
  SearchArgs search{.time_limit = 30};  // when the region is computed here, as `fbverify region`
};

// "0.1,-0.5,0.3" (active joints in model order, as `fbverify info` lists them) or
// "Joint_1=0.1,Joint_2=-0.5,...": every active joint once.
Eigen::VectorXd configuration(const RobotModel& robot, const std::string& text, const std::string& option) {
  const int np = robot.n_passive, na = robot.n_active;
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  const auto fail = [&](const std::string& why) {
    std::string names;
    for (int j = 0; j < na; ++j) names += (j ? "," : "") + robot.coordinates[np + j].name;
    throw InputError({option}, fmt::format("'{}': {}; give {} numbers (rad or m) in the order {}, or NAME=VALUE for "
                                           "each of them",
                                           text, why, na, names));
  };
  if (static_cast<int>(items.size()) != na) fail(fmt::format("{} values for {} active joints", items.size(), na));
  Eigen::VectorXd q(na);
  std::vector<bool> given(na, false);
  for (int k = 0; k < na; ++k) {
    std::string item = items[k];
    int j = k;
    if (const auto eq = item.find('='); eq != std::string::npos) {
      const std::string name = item.substr(0, eq);
      j = -1;
      for (int i = 0; i < na; ++i)
        if (robot.coordinates[np + i].name == name) j = i;
      if (j < 0) fail("no active joint is named '" + name + "'");
      item = item.substr(eq + 1);
    }
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) fail("'" + item + "' is not a finite number");
    if (given[j]) fail(robot.coordinates[np + j].name + " is given twice");
    given[j] = true;
    q[j] = v;
  }
  return q;
}

CrossCheckOptions cross_check_options(const GovernArgs& a) {
  CrossCheckOptions o;
  o.targets = a.cross_check;
  o.seed = a.seed;
  o.governor = a.governor;
  o.replay_time_step = a.replay_step;
  if (a.planner == "mpc") o.planner = MpcOptions{};
  return o;
}

int schedule_command(const GovernArgs& a, const RobotModel& robot, const ReferenceGovernor& governor) {
  const Eigen::VectorXd target = configuration(robot, a.to, "--to");
  const Eigen::VectorXd start = a.from.empty() ? arm_start(robot) : configuration(robot, a.from, "--from");
  if (!a.out.empty()) require_schedule_file(a.out);
  if (!governor.region().guaranteed) {
    std::cout << "region: NOT GUARANTEED: " << governor.region().why_not << "\nno schedule: nothing is proven\n";
    return exit_code::kInconclusive;
  }
  if (std::string why = governor.unusable(start); !why.empty())
    throw InputError({"--from"}, why + "; start from a configuration inside it");
  const MujocoModel mujoco(robot);
  GovernedSchedule s;
  if (a.figures.empty()) {
    s = governor.schedule(mujoco, governor.rest(start), start, target, a.governor);
  } else {
    const MoveComparison m = compare_move(robot, mujoco, governor, start, target, cross_check_options(a));
    write_move_figures(a.figures, robot, m, robot.name);
    s = m.schedule;
  }
  const ScheduleSource source{robot.model_file.string(), a.gains, a.region_json.empty() ? "(computed)" : a.region_json};
  if (!a.out.empty() && !s.set_points.empty()) write_schedule_file(a.out, robot, governor, s, source);
  if (a.json) {
    std::cout << schedule_json(robot, governor, s, source).dump(2) << "\n";
  } else {
    std::cout << fmt::format("region: GUARANTEED, sound level {:.6g}; from{} at rest to{}\n", governor.region().sound.level,
                             coordinate_values(robot, start, robot.n_passive), coordinate_values(robot, target, robot.n_passive));
    double worst = 0;
    for (const auto& p : s.set_points) worst = std::fmax(worst, p.bound);
    if (s.reached())
      std::cout << fmt::format("schedule: {} set points, the target's at t = {:.4g} s; every switch proven inside the "
                               "region (largest W bound {:.6g} < {:.6g}){}\n",
                               s.set_points.size(), s.time_reached - s.set_points.front().t, worst,
                               governor.region().sound.level, a.out.empty() ? "" : "; written to " + a.out);
    else
      std::cout << fmt::format("REFUSED: {}\n{}", s.refused,
                               s.set_points.size() > 1 && !a.out.empty() ? "the schedule so far is written to " + a.out + "\n" : "");
  }
  return s.reached() ? exit_code::kSuccess : exit_code::kNotCertified;
}

int govern_command(const GovernArgs& a) {
  const RobotModel robot = load_model(model_of_gains(a.gains, a.model));
  if (robot.n_active == 0) throw InputError({robot.model_file.string()}, "the model has no active joints to move");
  const PidController controller = pid_controller(load_gains(a.gains, robot), arm_start(robot));
  const RegionResult region = region_of_gains(a.region_json, a.gains, a.model, a.search, a.json, {});
  const ReferenceGovernor governor(robot, region, controller, a.region_json.empty() ? a.gains : a.region_json);
  if (a.cross_check == 0) return schedule_command(a, robot, governor);
  if (!region.guaranteed) {
    std::cout << "region: NOT GUARANTEED: " << region.why_not << "\nnothing to cross-check\n";
    return exit_code::kInconclusive;
  }
  const CrossCheckOptions o = cross_check_options(a);
  const MujocoModel mujoco(robot);
  const CrossCheck c = cross_check(robot, mujoco, governor, o);
  if (a.json) std::cout << cross_check_json(robot, c, o).dump(2) << "\n";
  else print_cross_check(std::cout, robot, c, o);
  return c.governed_outside == 0 ? exit_code::kSuccess : exit_code::kNotCertified;
}

}  // namespace

void register_govern(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("govern", "a set-point schedule to a target along which the closed loop provably stays "
                                           "in the region of `fbverify region` (reference governor)");
  static GovernArgs args;
  cmd->add_option("gains", args.gains, "gains file (fbverify or ROS control YAML; needs alpha)")->required();
  cmd->add_option("--model", args.model, "model file (default: the gains file's `model:`)");
  cmd->add_option("--region", args.region_json, "the region.json of `fbverify region --out` (default: computed here)");
  auto* to = cmd->add_option("--to", args.to, "target: active joint positions, Q1,Q2,... or NAME=VALUE,...");
  cmd->add_option("--from", args.from, "the arm at rest here, base at equilibrium, integral settled "
                                       "(default: the centre of the active ranges)");
  cmd->add_option("--out", args.out, "write the schedule: FILE.json (JointTrajectory-shaped) or FILE.csv");
  cmd->add_option("--period", args.governor.period, "seconds between decisions (default 0.01)")
      ->check(positive_number("seconds between decisions"));
  cmd->add_option("--max-time", args.governor.max_time, "refuse when the target is not reached by then, s (default 300)")
      ->check(positive_number("seconds"));
  cmd->add_option("--time-step", args.governor.time_step, "RK4 step of the prediction, s (default 0.0002)")
      ->check(positive_number("the RK4 step, s"));
  auto* cross = cmd->add_option("--cross-check", args.cross_check,
                                "instead: N random targets, governed and plain steps replayed in MuJoCo with V checked")
                    ->check(whole_number(1, std::numeric_limits<int>::max(), "targets"));
  cmd->add_option("--seed", args.seed, "with --cross-check: seed of the targets (default 1)")
      ->check(whole_number(0, std::numeric_limits<std::uint64_t>::max(), "a seed"))
      ->needs(cross);
  cmd->add_option("--replay-step", args.replay_step, "with --cross-check or --figures: RK4 step of the MuJoCo replay, s "
                                                     "(default 0.0002, the prediction's)")
      ->check(positive_number("the RK4 step, s"));
  cmd->add_option("--figures", args.figures, "with --to: W along the governed move and the plain step, and the "
                                             "schedule, as SVG and CSV into this folder")
      ->needs(to);
  cmd->add_option("--settle-time", args.governor.settle_time, "seconds predicted (and replayed) after the target's set "
                                                              "point (default 5)")
      ->check(positive_number("seconds"));
  cmd->add_option("--planner", args.planner, "with --cross-check: mpc also moves to each target with the "
                                             "model-predictive planner of `simulate --planner mpc` (default none)")
      ->check(CLI::IsMember({"none", "mpc"}))
      ->needs(cross);
  cmd->add_flag("--json", args.json, "JSON output");
  add_search_options(cmd, args.search);  // when the region is computed here
  to->excludes(cross);
  cmd->callback([&runner] {
    runner = [] {
      return guarded([] {
        if (args.cross_check == 0 && args.to.empty()) throw InputError({"govern"}, "give --to TARGET (or --cross-check N)");
        return govern_command(args);
      });
    };
  });
}

}  // namespace fbv::cli
