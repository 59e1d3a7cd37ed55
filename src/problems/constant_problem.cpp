#include "fbv/problems/constant_problem.hpp"

#include <cmath>

#include "fbv/core/rounding.hpp"

namespace fbv {

double ConstantProblem::estimate(std::span<const double> x) const {
  const double v = objective->estimate(x);
  if (!to_constant || std::isnan(v)) return v;
  RoundingScope rounding;
  return to_constant(v).midpoint();
}

ConstantProblem constant_problem(const RobotModel& robot, ConstantId id, double ball_radius) {
  ConstantProblem p;
  switch (info_of(id).family) {
    case ConstantFamily::kMassMatrix: p = detail::mass_matrix_problem(robot, id); break;
    case ConstantFamily::kGravity: p = detail::gravity_problem(robot, id); break;
    case ConstantFamily::kCoriolis: p = detail::coriolis_problem(robot); break;
    case ConstantFamily::kEquilibrium: p = detail::equilibrium_problem(robot); break;
    case ConstantFamily::kSuspension: return detail::suspension_problem(robot, id, ball_radius);
  }
  // The suspension's functions do not depend on the payload; the arm's do.
  if (robot.payload && !robot.payload->is_point()) detail::witness_at_admissible_payloads(p, robot);
  return p;
}

namespace detail {

bnb::Box full_domain(const RobotModel& robot) { return robot.domain(); }

bnb::Box passive_domain(const RobotModel& robot) {
  const auto d = robot.domain();
  return bnb::Box(d.begin(), d.begin() + robot.n_passive);
}

std::vector<std::string> coordinate_names(const RobotModel& robot, bool passive_only) {
  std::vector<std::string> names;
  const int n = passive_only ? robot.n_passive : robot.nq();
  for (int i = 0; i < n; ++i) names.push_back(robot.coordinates[i].name);
  return names;
}

ConstantProblem problem_over(const RobotModel& robot, ConstantId id) {
  const bool passive_only = info_of(id).domain != ConstantDomain::kFull;
  ConstantProblem p;
  p.id = id;
  p.domain = passive_only ? passive_domain(robot) : full_domain(robot);
  p.coordinates = coordinate_names(robot, passive_only);
  return p;
}

}  // namespace detail

}  // namespace fbv
