// Each constant of constant_id.hpp as an optimisation problem over the model's domain: what the
// search solves (fbv/constants/constants.hpp) and what the checker replays, cover by cover,
// without a search. Definitions: docs/method.md, "Constants". Where each problem is built:
//   lambda_max_H, lambda_min_H                    src/problems/mass_matrix_constants.cpp
//   max_norm_g, k_g                               src/problems/gravity_constants.cpp
//   k_C                                           src/problems/coriolis_constant.cpp
//   k_K, k_B (and the paper's k_K_paper, k_B_paper), {min,max}_lambda_{min,max}_{K,B}_s,
//   max_skew_{K,B}_s                              src/problems/suspension_constants.cpp
//   k_x                                           src/problems/equilibrium_bound.cpp
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fbv/bnb/box.hpp"
#include "fbv/bnb/cover.hpp"
#include "fbv/bnb/objective.hpp"
#include "fbv/problems/certified_constant.hpp"
#include "fbv/problems/constant_id.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv {

// The objective (its rigorous inclusion function and its fast point estimate), the domain over
// which it is maximised (kSupremum) or minimised (kInfimum), and the map from the objective's
// value to the constant's. benchmarks/sampling_bench.cpp samples the same problems.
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

// Whether a leaf of k_x's cover that was not excluded touches the boundary of the passive
// domain: it could hold an equilibrium that leaves the domain, where D says nothing, so k_x is
// not proven (CertifiedConstant::valid is false). The checker re-derives validity with it.
bool equilibria_may_reach_passive_boundary(const RobotModel& robot, const bnb::Cover& cover);

namespace detail {
// Shared by the problems' implementations.
bnb::Box full_domain(const RobotModel& robot);
bnb::Box passive_domain(const RobotModel& robot);
std::vector<std::string> coordinate_names(const RobotModel& robot, bool passive_only);
// The problem of `id` over its ConstantDomain (a ball's constraint aside), without its objective yet.
ConstantProblem problem_over(const RobotModel& robot, ConstantId id);
// The problems, by family (each built where its constants are documented, see the top).
ConstantProblem mass_matrix_problem(const RobotModel& robot, ConstantId id);
ConstantProblem gravity_problem(const RobotModel& robot, ConstantId id);
ConstantProblem coriolis_problem(const RobotModel& robot);
ConstantProblem equilibrium_problem(const RobotModel& robot);
ConstantProblem suspension_problem(const RobotModel& robot, ConstantId id, double ball_radius);
// For a robot with a payload range: the objective keeps its enclosure over every payload, and its
// witnesses are evaluated at the best of the admissible candidates (payload_candidates), recorded
// as "payload.*" witness entries (src/problems/payload_witness.cpp).
void witness_at_admissible_payloads(ConstantProblem& problem, const RobotModel& robot);
}  // namespace detail

}  // namespace fbv
