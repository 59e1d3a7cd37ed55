#include "fbv/govern/reference_governor.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <optional>

#include "fbv/core/rounding.hpp"
#include "fbv/dynamics/passive_equilibrium.hpp"
#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/simulate/experiment.hpp"

namespace fbv {
namespace {

// 2^-40 of the remaining way: below any step a joint resolves.
constexpr int kMaxHalvings = 40;

// x_p* of the arm at x_a, enclosed: Newton's method from the preloaded rest position, then
// Krawczyk's test on growing boxes (as k_x's witnesses are proven).
std::optional<IntervalVectorX> proven_equilibrium(const RobotModel& robot, const Eigen::VectorXd& x_a) {
  const int np = robot.n_passive;
  Eigen::VectorXd x(robot.nq());
  x << Eigen::VectorXd::Zero(np), x_a;
  const auto solved = newton_passive_equilibrium(robot, robot.rigid.cast<double>(), x);
  if (!solved) return std::nullopt;
  RoundingScope rounding;
  for (double delta : {1e-12, 1e-10, 1e-8, 1e-6})
    if (auto box = krawczyk_passive_equilibrium(robot, *solved, delta)) {
      for (int i = 0; i < np; ++i)
        if (!robot.coordinates[i].range.contains((*box)[i])) return std::nullopt;
      return box;
    }
  return std::nullopt;
}

}  // namespace

ReferenceGovernor::ReferenceGovernor(const RobotModel& robot, const RegionResult& region, const PidController& controller,
                                     const std::string& region_source)
    : robot_(robot), region_(region), controller_(controller), margin_(active_target_margin(region)) {
  if (region.n_passive != robot.n_passive || !region.constants.alpha.contains(controller.alpha))
    throw InputError({region_source}, fmt::format("this region is not for these gains (its alpha [{:g}, {:g}], the "
                                                  "gains' {:g}): run `fbverify region` on them",
                                                  region.constants.alpha.lower(), region.constants.alpha.upper(),
                                                  controller.alpha));
}

std::string ReferenceGovernor::unusable(const Eigen::VectorXd& set_point) const {
  if (!region_.guaranteed) return "no proven region: " + region_.why_not;
  const int np = robot_.n_passive;
  for (int j = 0; j < robot_.n_active; ++j) {
    const Coordinate& c = robot_.coordinates[np + j];
    if (c.periodic()) continue;
    if (!(c.range.lower() + margin_ <= set_point[j] && set_point[j] <= c.range.upper() - margin_))
      return fmt::format("{} = {:.6g} is not at least {:.3g} inside its range [{:g}, {:g}] (the region's ||x~_a|| "
                         "extent): the arm could leave the domain D the region is proven on",
                         c.name, set_point[j], margin_, c.range.lower(), c.range.upper());
  }
  if (!proven_equilibrium(robot_, set_point))
    return "no base equilibrium inside the passive domain is proven for the arm at" +
           coordinate_values(robot_, set_point, robot_.n_passive);
  return "";
}

ClosedLoopState ReferenceGovernor::switched(const ClosedLoopState& s, const Eigen::VectorXd& from,
                                            const Eigen::VectorXd& to) const {
  ClosedLoopState out = s;
  out.a_hat += (to - from) / controller_.alpha;
  return out;
}

SetPointCheck ReferenceGovernor::check(const ClosedLoopState& s, const Eigen::VectorXd& set_point) const {
  SetPointCheck c;
  if (!region_.guaranteed) {
    c.why = "no proven region: " + region_.why_not;
    return c;
  }
  const auto x_d = proven_equilibrium(robot_, set_point);
  if (!x_d) {
    c.why = "no base equilibrium proven for the arm at" + coordinate_values(robot_, set_point, robot_.n_passive);
    return c;
  }
  return check_at(s, *x_d);
}

SetPointCheck ReferenceGovernor::check_at(const ClosedLoopState& s, const IntervalVectorX& x_d) const {
  SetPointCheck c;
  RoundingScope rounding;
  const int n = robot_.nq(), na = robot_.n_active;
  IntervalVectorX x_tilde(n), x_dot(n);
  for (int i = 0; i < n; ++i) {
    x_tilde[i] = Interval(s.x[i]) - x_d[i];
    x_dot[i] = Interval(s.xd[i]);
  }
  // alpha/2 a~' K_I a~ with a~ = a^ - K_I^-1 g_a(x_d): = alpha/2 (K_I a^ - g_a)' K_I^-1 (K_I a^ - g_a)
  // <= alpha/2 ||K_I a^ - g_a||^2 / lambda_min(K_I), exact for K_I a multiple of the identity.
  if (!(region_.constants.lambda_min_KI > 0)) {
    c.why = "lambda_min(K_I) is not proven positive";
    return c;
  }
  const IntervalVectorX g = effective_gravity<Interval>(robot_, robot_.rigid, x_d);
  Interval residual2(0.0);
  for (int i = 0; i < na; ++i) {
    Interval r = -g[robot_.n_passive + i];
    for (int k = 0; k < na; ++k) r += Interval(controller_.K_I(i, k)) * Interval(s.a_hat[k]);
    residual2 += sqr(r);
  }
  const Interval integral = Interval(0.5) * Interval(controller_.alpha) * residual2 /
                            Interval(region_.constants.lambda_min_KI);
  c.admissible = inside_region(region_, x_tilde, x_dot, integral, &c.bound);
  if (!c.admissible)
    c.why = fmt::format("the state is outside the region of the set point (W <= {:.6g}, level {:.6g})", c.bound,
                        region_.sound.level);
  return c;
}

ClosedLoopState ReferenceGovernor::rest(const Eigen::VectorXd& x_a) const {
  ClosedLoopState s = rest_state(robot_, x_a);
  const Eigen::VectorXd g = effective_gravity<double>(robot_, robot_.rigid.cast<double>(), s.x);
  s.a_hat = controller_.K_I.fullPivLu().solve(g.tail(robot_.n_active));
  return s;
}

GovernedSchedule ReferenceGovernor::schedule(const MujocoModel& mujoco, const ClosedLoopState& from,
                                             const Eigen::VectorXd& from_set_point, const Eigen::VectorXd& target,
                                             const GovernorOptions& options) const {
  GovernedSchedule out;
  for (const auto* point : {&from_set_point, &target})
    if (std::string why = unusable(*point); !why.empty()) {
      out.refused = (point == &target ? "the target: " : "the starting set point: ") + why;
      return out;
    }
  const SetPointCheck start = check(from, from_set_point);
  if (!start.admissible) {
    out.refused = "the starting state: " + start.why;
    return out;
  }
  out.start_set_point = from_set_point;
  out.set_points.push_back({from.t, from_set_point, 0.0, start.bound});
  if (from_set_point == target) out.time_reached = from.t;
  const auto target_equilibrium = proven_equilibrium(robot_, target);
  if (!target_equilibrium) {  // unusable(target) proved it: only a changed proof gets here
    out.refused = "the target: no base equilibrium proven";
    return out;
  }
  const long steps_per_period = std::max(1L, std::lround(options.period / options.time_step));
  const SimulationOptions segment{.time_step = options.time_step,
                                  .duration = static_cast<double>(steps_per_period) * options.time_step};
  ClosedLoopState state = from;
  Eigen::VectorXd r = from_set_point;
  long step = 0;
  const auto advance = [&](double duration) {
    PidController c = controller_;
    c.target = r;
    const ClosedLoop loop(robot_, mujoco, c);
    SimulationOptions o = segment;
    o.duration = duration;
    const std::vector<ClosedLoopState> run = loop.simulate(state, o);
    for (std::size_t k = 1; k < run.size(); ++k)
      if (++step % options.keep_every == 0) {
        out.predicted.push_back(run[k]);
        out.predicted.back().t = from.t + static_cast<double>(step) * options.time_step;
      }
    state = run.back();
    state.t = from.t + static_cast<double>(step) * options.time_step;  // not accumulated segment by segment
    return state.x.allFinite() && state.xd.allFinite() && state.a_hat.allFinite();
  };
  out.predicted.push_back(state);
  while (r != target) {
    if (state.t - from.t >= options.max_time) {
      const double done = 1.0 - (target - r).norm() / (target - from_set_point).norm();
      out.refused = fmt::format("the set point has come {:.3g}% of the way in {:g} s (--max-time): the region "
                                "admits no faster schedule from these states",
                                100 * done, options.max_time);
      return out;
    }
    // The largest admissible fraction of the remaining way: 1; else halve until one is
    // admissible (the region may admit only a tiny part of a long move), then bisect between it
    // and its double.
    double fraction = 1;
    SetPointCheck best = check_at(switched(state, r, target), *target_equilibrium);
    const auto admits = [&](double f) {
      const Eigen::VectorXd candidate = r + f * (target - r);
      SetPointCheck c = check(switched(state, r, candidate), candidate);
      if (!c.admissible) return false;
      fraction = f;
      best = std::move(c);
      return true;
    };
    if (!best.admissible) {
      fraction = 0;
      double hi = 1;
      for (int halving = 0; halving < kMaxHalvings && !admits(hi / 2); ++halving) hi /= 2;
      for (int b = 0; fraction > 0 && b < options.bisections; ++b) {
        const double mid = (fraction + hi) / 2;
        if (!admits(mid)) hi = mid;
      }
    }
    if (fraction > 0) {
      const Eigen::VectorXd next = fraction == 1 ? target : Eigen::VectorXd(r + fraction * (target - r));
      state = switched(state, r, next);
      r = next;
      // A trajectory's times increase: a move at t = 0 replaces the starting set point.
      if (out.set_points.back().t == state.t) out.set_points.pop_back();
      out.set_points.push_back({state.t, r, fraction, best.bound});
      if (r == target) out.time_reached = state.t;
    }
    if (!advance(segment.duration)) {
      out.refused = "the predicted state is not finite";
      return out;
    }
  }
  if (!advance(options.settle_time)) out.refused = "the predicted state is not finite";
  return out;
}

}  // namespace fbv
