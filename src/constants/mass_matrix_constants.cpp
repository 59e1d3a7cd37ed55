// lambda_max_H and lambda_min_H: extreme eigenvalues of H(x) over the domain.
#include <stdexcept>

#include "fbv/constants/constants.hpp"
#include "fbv/constants/matrix_eigen_objective.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {

ConstantProblem detail::mass_matrix_problem(const RobotModel& robot, const std::string& name) {
  if (name != "lambda_max_H" && name != "lambda_min_H") throw std::invalid_argument("not a mass-matrix constant: " + name);
  const bool largest = name == "lambda_max_H";
  auto h = [&robot, point_model = robot.rigid.cast<double>()](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    if constexpr (std::is_same_v<S, double>)
      return mass_matrix_of<S>(point_model, x);
    else
      return mass_matrix_of<S>(robot.rigid, x);
  };
  ConstantProblem p = problem_over(robot, name, largest ? Sense::kSupremum : Sense::kInfimum, false);
  p.objective = std::make_unique<MatrixEigenObjective<decltype(h)>>(
      std::move(h), robot.nq(), largest ? EigenQuantity::kLargest : EigenQuantity::kSmallest, BoxConstraint{},
      largest ? 1 : 2);
  return p;
}

CertifiedConstant lambda_max_H(const RobotModel& robot, const ConstantsOptions& options) {
  return detail::solve(constant_problem(robot, "lambda_max_H"), options);
}

CertifiedConstant lambda_min_H(const RobotModel& robot, const ConstantsOptions& options) {
  return detail::solve(constant_problem(robot, "lambda_min_H"), options);
}

}  // namespace fbv
