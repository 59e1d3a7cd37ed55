// The constants of the paper's conditions (45)-(50), certified over the model's domain D.
// Each is an enclosure [lower, upper] of the exact constant: for a supremum, `lower` is a
// rigorous lower bound of the value at the witness point and `upper` a proven bound over the
// whole domain; for an infimum, `lower` is the proven bound and `upper` the witness value.
// Definitions: docs/method.md, "Constants"; identifiers: constant_id.hpp. Where each is computed:
//   lambda_max_H, lambda_min_H                    src/constants/mass_matrix_constants.cpp
//   max_norm_g, k_g                               src/constants/gravity_constants.cpp
//   k_C                                           src/constants/coriolis_constant.cpp
//   k_K, k_B (and the paper's k_K_paper, k_B_paper), {min,max}_lambda_{min,max}_{K,B}_s,
//   max_skew_{K,B}_s                              src/constants/suspension_constants.cpp
//   k_x                                           src/constants/equilibrium_bound.cpp
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fbv/bnb/maximize.hpp"
#include "fbv/constants/constant_id.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv {

struct CertifiedConstant {
  ConstantId id = ConstantId::kLambdaMaxH;
  double lower = 0, upper = 0;
  std::vector<std::pair<std::string, double>> witness;  // coordinate -> value
  bnb::Status status = bnb::Status::kGapReached;
  std::size_t boxes = 0;
  double seconds = 0;
  std::vector<bnb::GapMilestone> milestones;
  std::vector<std::string> cover_coordinates;  // the cover's dimensions, in order
  bnb::Cover cover;
  std::string note;  // e.g. how the domain was restricted, or an analytic shortcut
  bool valid = true;  // false: the enclosure could not be proven (see note); never certify on it

  const char* name() const { return to_string(id); }
  Sense sense() const { return info_of(id).sense; }
  double relative_gap() const { return bnb::relative_gap(lower, upper); }
  // The side of the enclosure that makes the paper's conditions hardest.
  double conservative() const { return sense() == Sense::kSupremum ? upper : lower; }
};

// k = k_g + k_K k_x (42): the bound on the gradient of the arm's gravity and the suspension's
// spring force over D that (46)-(50) use. The one formula the conditions and the printed
// constants share.
template <class S>
S k_of_gravity_and_springs(const S& k_g, const S& k_K, const S& k_x) {
  return k_g + k_K * k_x;
}

struct ConstantsOptions {
  double relative_gap = 1e-3;
  double time_limit_seconds = 0;  // per constant; 0: none
  std::size_t max_boxes = 2'000'000;
  int threads = 0;
  bool progress = false;
};

struct ConstantsReport {
  std::string model;
  std::vector<std::pair<std::string, Interval>> domain;
  std::vector<CertifiedConstant> constants;

  // get: the caller asked compute_constants for it (std::logic_error otherwise).
  const CertifiedConstant& get(ConstantId id) const;
  const CertifiedConstant* find(ConstantId id) const;  // nullptr: not computed
};

// One constant as an optimisation problem: the objective (its rigorous inclusion function and
// its fast point estimate), the domain over which it is maximised (kSupremum) or minimised
// (kInfimum), and the map from the objective's value to the constant's. The functions below
// solve exactly these problems; benchmarks/sampling_bench.cpp samples the same ones.
// The objective refers to the robot: the problem must not outlive it.
struct ConstantProblem {
  ConstantId id = ConstantId::kLambdaMaxH;
  std::unique_ptr<bnb::Objective> objective;
  bnb::Box domain;
  std::vector<std::string> coordinates;  // the domain's dimensions, in order
  // Increasing; an enclosure of the constant when the objective's value is v (max_norm_g is
  // searched on ||g_eff||^2: sqrt(v); k_K_paper, k_B_paper: n_p v). Empty: the identity. Needs round-upward.
  std::function<Interval(double)> to_constant;
  std::string note;  // how the bounds are obtained, when it is not plain: the result's note

  Sense sense() const { return info_of(id).sense; }

  // The constant's function at a point, from the objective's fast estimate: no rigour, NaN
  // where the point is infeasible or the estimate fails (k_x: no equilibrium found).
  double estimate(std::span<const double> x) const;
};

// The problem of the constant `id`. For the minima over ConstantDomain::kKxBall the feasible set
// is ||x_p|| <= ball_radius (ignored by the other constants).
ConstantProblem constant_problem(const RobotModel& robot, ConstantId id, double ball_radius = 0);

// All constants, in dependency order (k_x before the eigenvalue bounds on ||x_p|| <= k_x), or
// only those in `ids` (plus k_x when a bound over ||x_p|| <= k_x is asked for). Throws
// InputError naming the model file when a proven bound is not finite (the model overflows).
// `proven`: constants already proven for this robot (reuse_certified_constants), taken instead
// of searched; a minimum over ||x_p|| <= k_x is taken only with k_x, and must have been proven
// over the ball of that k_x's upper end.
ConstantsReport compute_constants(const RobotModel& robot, const ConstantsOptions& options,
                                  const std::vector<ConstantId>& ids = {},
                                  const std::vector<CertifiedConstant>& proven = {});

// One constant, searched by branch and bound over its problem. A minimum over kKxBall is proven
// and attained over ||x_p|| <= ball_radius; certify_ball_minimum is what the conditions use.
CertifiedConstant certify_constant(const RobotModel& robot, ConstantId id, const ConstantsOptions& options,
                                   double ball_radius = 0);
// A minimum over ||x_p|| <= k_x given k_x's enclosure: proven over the ball of k_x's upper end,
// its witness in the ball of the lower end, so that both sides hold whatever k_x exactly is.
CertifiedConstant certify_ball_minimum(const RobotModel& robot, ConstantId id, const Interval& k_x,
                                       const ConstantsOptions& options);
// Whether a leaf of k_x's cover that was not excluded touches the boundary of the passive
// domain: it could hold an equilibrium that leaves the domain, where D says nothing, so k_x is
// not proven (CertifiedConstant::valid is false). The checker re-derives validity with it.
bool equilibria_may_reach_passive_boundary(const RobotModel& robot, const bnb::Cover& cover);

namespace detail {
// Shared by the constants' implementations.
bnb::Box full_domain(const RobotModel& robot);
bnb::Box passive_domain(const RobotModel& robot);
bnb::Options engine_options(const ConstantsOptions& options, const std::string& label);
CertifiedConstant from_result(ConstantId id, const bnb::Result& r, const std::vector<std::string>& coordinates);
std::vector<std::string> coordinate_names(const RobotModel& robot, bool passive_only);
// The problem of `id` over its ConstantDomain (a ball's constraint aside), without its objective yet.
ConstantProblem problem_over(const RobotModel& robot, ConstantId id);
// Certifies a problem: maximise or minimise, map the bounds through to_constant (outward).
CertifiedConstant solve(const ConstantProblem& problem, const ConstantsOptions& options);
// The problems, by family (each built where its constants are documented, see the top).
ConstantProblem mass_matrix_problem(const RobotModel& robot, ConstantId id);
ConstantProblem gravity_problem(const RobotModel& robot, ConstantId id);
ConstantProblem coriolis_problem(const RobotModel& robot);
ConstantProblem equilibrium_problem(const RobotModel& robot);
ConstantProblem suspension_problem(const RobotModel& robot, ConstantId id, double ball_radius);
// For a robot with a payload range: the objective keeps its enclosure over every payload, and its
// witnesses are evaluated at the best of the admissible candidates (payload_candidates), recorded
// as "payload.*" witness entries (src/constants/payload_witness.cpp).
void witness_at_admissible_payloads(ConstantProblem& problem, const RobotModel& robot);
}  // namespace detail

}  // namespace fbv
