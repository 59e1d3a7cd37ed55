#include "fbv/simulate/region_check.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>
#include <random>

#include "fbv/dynamics/potential_energy.hpp"
#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/simulate/experiment.hpp"

namespace fbv {
namespace {

// Rejection sampling inside a slice: the slice fills a fair part of its extent rectangle (xi_sound
// is a convex quadratic in the two norms), so failing this many times means the level leaves no
// room, not bad luck.
constexpr int kMaxTries = 100'000;

Eigen::MatrixXd block_diagonal(const Eigen::MatrixXd& passive, const Eigen::MatrixXd& active) {
  const Eigen::Index np = passive.rows(), na = active.rows();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(np + na, np + na);
  m.topLeftCorner(np, np) = passive;
  m.bottomRightCorner(na, na) = active;
  return m;
}

// Uniform on the unit sphere of R^dim: a point of the cube [-1, 1]^dim kept when inside the unit
// ball (away from 0), then normalised.
Eigen::VectorXd random_direction(std::mt19937_64& rng, int dim) {
  Eigen::VectorXd v(dim);
  for (;;) {
    for (int i = 0; i < dim; ++i) v[i] = 2 * unit_uniform(rng) - 1;
    const double norm = v.norm();
    if (norm > 1e-3 && norm <= 1) return v / norm;
  }
}

}  // namespace

LyapunovFunction::LyapunovFunction(const RobotModel& robot, const PidController& controller)
    : robot_(robot), rigid_(robot.rigid.cast<double>()), controller_(controller) {
  x_d_.resize(robot.nq());
  x_d_ << base_equilibrium(robot, controller.target), controller.target;
  g_d_ = effective_gravity<double>(robot, rigid_, x_d_);
  a_ = controller.K_I.fullPivLu().solve(g_d_.tail(robot.n_active));
  potential_d_ = potential(x_d_);
}

double LyapunovFunction::potential(const Eigen::VectorXd& x) const {
  DataTpl<double> data(rigid_);
  double p = potential_energy(rigid_, data, x);
  // The preload carries the weight along these coordinates: the plant feels g_k = 0 there.
  for (std::size_t k = 0; k < robot_.weight_cancelled.size(); ++k)
    p -= robot_.cancelled_weight[k].midpoint() * x[robot_.weight_cancelled[k]];
  return p;
}

double LyapunovFunction::operator()(const ClosedLoopState& s) const {
  const int np = robot_.n_passive;
  const PidController& c = controller_;
  const double alpha = c.alpha;
  const Eigen::VectorXd x_tilde = s.x - x_d_, sliding = s.xd + alpha * x_tilde, a_tilde = s.a_hat - a_;
  const Eigen::MatrixXd H = mass_matrix_of<double>(rigid_, s.x);
  const Eigen::VectorXd x_p = s.x.head(np);
  const Eigen::MatrixXd K = block_diagonal(suspension_stiffness<double>(robot_, x_p), c.K_P - c.K_I / alpha);
  const Eigen::MatrixXd B = block_diagonal(suspension_damping<double>(robot_, x_p), c.K_D);
  return 0.5 * sliding.dot(H * sliding) + 0.5 * x_tilde.dot(K * x_tilde) + (potential(s.x) - potential_d_) +
         0.5 * alpha * a_tilde.dot(c.K_I * a_tilde) + 0.5 * alpha * x_tilde.dot(B * x_tilde) -
         0.5 * alpha * alpha * x_tilde.dot(H * x_tilde) - x_tilde.dot(g_d_);
}

LyapunovCheck check_lyapunov(std::span<const double> t, std::span<const double> v, const LyapunovTolerance& tol) {
  if (t.size() != v.size() || v.empty()) throw std::invalid_argument("check_lyapunov: t and V must be non-empty, same size");
  LyapunovCheck c;
  c.initial = c.max_after_start = c.final = v[0];
  const double scale = std::fmax(std::fabs(c.initial), 1e-300);
  c.max_step_increase = v.size() > 1 ? -std::numeric_limits<double>::infinity() : 0.0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    c.final = v[k];
    c.max_step_increase = std::fmax(c.max_step_increase, (v[k] - v[k - 1]) / scale);
    if (k == 1 || v[k] > c.max_after_start || std::isnan(v[k])) {
      c.max_after_start = v[k];
      c.time_of_max = t[k];
      if (std::isnan(v[k])) break;
    }
  }
  c.relative_increase = (c.max_after_start - c.initial) / scale;
  c.ok = c.max_after_start <= c.initial + tol.relative * std::fabs(c.initial) + tol.absolute;  // false on NaN
  return c;
}

SamplingRegion sampling_region(const RegionResult& region, double level) {
  SamplingRegion s{region, region.guaranteed};
  if (level > 0) {
    s.proven = region.guaranteed && level <= region.sound.level;
    s.region.sound.level = level;
    // inside_region answers for guaranteed regions only; here it is asked about the sublevel
    // set at `level`, which `proven` (not this flag) says whether anything proves.
    s.region.guaranteed = true;
  }
  return s;
}

std::vector<RegionSample> sample_region(const RobotModel& robot, const SamplingRegion& region,
                                        const LyapunovFunction& v, int count, std::uint64_t seed) {
  const RegionResult& r = region.region;
  if (r.n_passive != robot.n_passive)
    throw InputError({r.model}, fmt::format("the region is for a model with {} passive coordinates, not {}: "
                                            "compute it for this model",
                                            r.n_passive, robot.n_passive));
  const int n = robot.nq(), np = robot.n_passive;
  std::mt19937_64 rng(seed);
  std::vector<RegionSample> samples;
  for (int k = 0; k < count; ++k) {
    const Slice slice = k < (count + 1) / 2 ? Slice::kActiveRest : Slice::kPassiveRest;
    const bool active_rest = slice == Slice::kActiveRest;
    const int first = active_rest ? 0 : np, dim = active_rest ? np : robot.n_active;
    const Norms extent = rectangle(r.xi_sound, r.sound.level,
                                   active_rest ? std::array<bool, 4>{true, false, true, false}
                                               : std::array<bool, 4>{false, true, false, true})
                             .extent;
    const double position = active_rest ? extent.xp : extent.xa, velocity = active_rest ? extent.vp : extent.va;
    Eigen::VectorXd x_tilde = Eigen::VectorXd::Zero(n), x_dot = Eigen::VectorXd::Zero(n);
    bool inside = false;
    for (int tries = 0; tries < kMaxTries && !inside && (position > 0 || velocity > 0); ++tries) {
      x_tilde.segment(first, dim) = position * unit_uniform(rng) * random_direction(rng, dim);
      x_dot.segment(first, dim) = velocity * unit_uniform(rng) * random_direction(rng, dim);
      inside = inside_region(r, x_tilde, x_dot, 0.0);
    }
    if (!inside)
      throw InputError({r.gains}, fmt::format("no state of the {} slice is inside the level {:.6g}: choose a larger "
                                              "--level",
                                              to_string(slice), r.sound.level));
    ClosedLoopState initial{0.0, v.equilibrium() + x_tilde, x_dot, v.integral_equilibrium()};
    samples.push_back({slice, std::move(initial)});
  }
  return samples;
}

std::vector<RegionTrajectory> check_region_samples(const RobotModel& robot, const MujocoModel& mujoco,
                                                   const PidController& controller, const LyapunovFunction& v,
                                                   const std::vector<RegionSample>& samples,
                                                   const RegionCheckOptions& options) {
  std::vector<RegionTrajectory> results(samples.size());
  const ClosedLoop loop(robot, mujoco, controller);
  tbb::parallel_for(std::size_t(0), samples.size(), [&](std::size_t k) {
    const std::vector<ClosedLoopState> trajectory = loop.simulate(samples[k].initial, options.simulation);
    std::vector<double> t, values;
    t.reserve(trajectory.size());
    values.reserve(trajectory.size());
    for (const auto& s : trajectory) t.push_back(s.t), values.push_back(v(s));
    RegionTrajectory& r = results[k];
    r.sample = samples[k];
    r.lyapunov = check_lyapunov(t, values, options.lyapunov);
    const ClosedLoopState& last = trajectory.back();
    r.diverged = !last.x.allFinite() || !last.xd.allFinite() || !last.a_hat.allFinite();
    r.final_position_error = (last.x - v.equilibrium()).norm();
    r.final_velocity = last.xd.norm();
    r.converged = !r.diverged && r.lyapunov.final <= options.convergence.fraction * r.lyapunov.initial;
  });
  return results;
}

}  // namespace fbv
