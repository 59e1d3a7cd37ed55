// The region-of-attraction cross-check (`fbverify simulate GAINS --from-region N`): initial
// states sampled inside the region `fbverify region` proves (docs/region.md), each simulated in
// MuJoCo; along every trajectory the Lyapunov function V (15) must never exceed its initial
// value and the state must converge to the target, or the state is a counterexample. What is
// sampled and what a counterexample means: docs/simulation.md, "Region-of-attraction
// cross-check".
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "fbv/region/region.hpp"
#include "fbv/simulate/closed_loop.hpp"

namespace fbv {

// V (15) minus V(x_d) (the constant the theorem subtracts), in double, for one target:
//   V = 1/2 s^T H s + 1/2 x~^T K x~ + P_g + alpha/2 a~^T K_I a~ + alpha/2 x~^T B x~
//       - alpha^2/2 x~^T H x~ - x~^T g(x_d),     s = xd + alpha x~,  a~ = a^ - K_I^-1 g_a(x_d),
// K = diag(K_s(x_p), K_P - K_I/alpha), B = diag(B_s(x_p), K_D) (10), (11) at the current x_p,
// H from fbverify's CRBA, P_g its potential energy with the preload's weight term removed (so
// that dP_g/dx is the effective g the simulated plant feels), the gains the controller's.
class LyapunovFunction {
 public:
  // x_d = (x_p*, controller.target), x_p* the base equilibrium of the target.
  LyapunovFunction(const RobotModel& robot, const PidController& controller);

  double operator()(const ClosedLoopState& s) const;

  const Eigen::VectorXd& equilibrium() const { return x_d_; }
  // a^ at which a~ = 0: K_I^-1 g_a(x_d).
  const Eigen::VectorXd& integral_equilibrium() const { return a_; }

 private:
  double potential(const Eigen::VectorXd& x) const;  // P_g (effective)

  const RobotModel& robot_;
  ModelTpl<double> rigid_;
  PidController controller_;
  Eigen::VectorXd x_d_, g_d_, a_;
  double potential_d_ = 0;
};

// The check on one V(t): max over t of V(t) <= V(0) + relative |V(0)| + absolute. The tolerance
// covers the integrator's error, not a real increase: along an exact trajectory V decreases
// strictly away from the equilibrium.
struct LyapunovTolerance {
  double relative = 1e-6;
  double absolute = 1e-9;  // J: above P_g's rounding (|P_g| ~ 1e3 J times 1e-16)
};

struct LyapunovCheck {
  double initial = 0, final = 0;   // V(0), V(T)
  double max_after_start = 0;      // max over t > 0 of V(t)
  double time_of_max = 0;
  double relative_increase = 0;    // (max_after_start - V(0)) / |V(0)|: negative when V never returns to V(0)
  // max over steps of V(t_k) - V(t_k-1), relative to |V(0)|: > 0 where V grew for a step, which
  // (15)'s dV/dt <= l < 0 excludes inside the region, up to the integrator's and rounding's
  // error near the equilibrium (reported, not a verdict: the verdict is max V <= V(0)).
  double max_step_increase = 0;
  bool ok = true;
};
LyapunovCheck check_lyapunov(std::span<const double> t, std::span<const double> v, const LyapunovTolerance& tol = {});

// Convergence in finite time: V(T) <= fraction V(0), i.e. the trajectory has come down 99% of
// the way in V (15) (which bounds ||x~||^2, ||xd||^2 and ||a~||^2 from above up to constants).
// Not a fixed distance: the integral mode is slow (rate ~ K_I/K_P), so the error left after T
// seconds scales with the initial one.
struct ConvergenceTolerance {
  double fraction = 1e-2;
};

// Where the samples come from: a region (computed, or read from region.json) and the level
// sampled at. `proven` only when the region is guaranteed and the level does not exceed its
// sound level; otherwise the set is the sublevel set {xi_sound + alpha/2 a~^T K_I a~ < level}
// of the region's coefficients, not a proven region.
struct SamplingRegion {
  RegionResult region;  // region.sound.level is the level sampled at
  bool proven = false;
};
// The region as computed; `level` > 0 replaces its level (not proven above the sound level).
SamplingRegion sampling_region(const RegionResult& region, double level = 0);

struct RegionSample {
  Slice slice;
  ClosedLoopState initial;
};

// `count` initial states, the first half on the active-rest slice, the rest on passive-rest;
// deterministic for a seed. Throws InputError when the level leaves no room (no sample inside
// after many tries).
std::vector<RegionSample> sample_region(const RobotModel& robot, const SamplingRegion& region,
                                        const LyapunovFunction& v, int count, std::uint64_t seed);

struct RegionTrajectory {
  RegionSample sample;
  LyapunovCheck lyapunov;
  double final_position_error = 0, final_velocity = 0;  // ||x~(T)||, ||xd(T)|| (reported)
  bool converged = false, diverged = false;
  bool counterexample() const { return diverged || !converged || !lyapunov.ok; }
};

struct RegionCheckOptions {
  SimulationOptions simulation;
  LyapunovTolerance lyapunov;
  ConvergenceTolerance convergence;
};

// Simulates every sample under `controller` (whose target is V's), in parallel; results in
// sample order.
std::vector<RegionTrajectory> check_region_samples(const RobotModel& robot, const MujocoModel& mujoco,
                                                   const PidController& controller, const LyapunovFunction& v,
                                                   const std::vector<RegionSample>& samples,
                                                   const RegionCheckOptions& options);

}  // namespace fbv
