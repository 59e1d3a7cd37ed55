// The constants of the paper's conditions (45)-(50), certified over the model's domain D by
// branch and bound over their problems (fbv/problems/constant_problem.hpp). Each result is an
// enclosure and its cover (fbv/problems/certified_constant.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fbv/problems/certified_constant.hpp"
#include "fbv/problems/constant_problem.hpp"
#include "fbv/search/maximize.hpp"

namespace fbv {

struct ConstantsOptions {
  double relative_gap = 1e-3;
  double time_limit_seconds = 0;  // per constant; 0: none
  std::size_t max_boxes = 2'000'000;
  int threads = 0;
  bool progress = false;
};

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

// The constant that a search result over the whole of `problem` (of this robot) proves, in the
// objective's terms as maximize() and minimize() report it: its bounds mapped through
// to_constant (outward), the problem's note, and for k_x the check of the passive boundary. The
// one ending of every search, whole (certify_constant) or merged from pieces (fbv/shard).
CertifiedConstant constant_of_result(const RobotModel& robot, const ConstantProblem& problem, bnb::Result result);

namespace detail {
bnb::Options engine_options(const ConstantsOptions& options, const std::string& label);
CertifiedConstant from_result(ConstantId id, const bnb::Result& r, const std::vector<std::string>& coordinates);
// Maximises or minimises the problem's objective over `domain` (its own, or a piece of it), as
// its sense says.
bnb::Result search(const ConstantProblem& problem, const bnb::Box& domain, const bnb::Options& engine);
}  // namespace detail

}  // namespace fbv
