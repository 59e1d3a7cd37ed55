// lambda_max_H and lambda_min_H: extreme eigenvalues of H(x) over the domain.
#include "fbv/constants/constants.hpp"
#include "fbv/constants/matrix_eigen_objective.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {
namespace {

CertifiedConstant mass_matrix_eigenvalue(const RobotModel& robot, const ConstantsOptions& options,
                                         const std::string& name, EigenQuantity quantity) {
  const ModelTpl<double> point_model = robot.rigid.cast<double>();
  auto h = [&](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    if constexpr (std::is_same_v<S, double>)
      return mass_matrix_of<S>(point_model, x);
    else
      return mass_matrix_of<S>(robot.rigid, x);
  };
  MatrixEigenObjective objective(h, robot.nq(), quantity);
  const auto names = detail::coordinate_names(robot, false);
  const auto engine = detail::engine_options(options, name);
  if (quantity == EigenQuantity::kLargest)
    return detail::from_result(name, Sense::kSupremum, bnb::maximize(objective, detail::full_domain(robot), engine), names);
  return detail::from_result(name, Sense::kInfimum, bnb::minimize(objective, detail::full_domain(robot), engine), names);
}

}  // namespace

CertifiedConstant lambda_max_H(const RobotModel& robot, const ConstantsOptions& options) {
  return mass_matrix_eigenvalue(robot, options, "lambda_max_H", EigenQuantity::kLargest);
}

CertifiedConstant lambda_min_H(const RobotModel& robot, const ConstantsOptions& options) {
  return mass_matrix_eigenvalue(robot, options, "lambda_min_H", EigenQuantity::kSmallest);
}

}  // namespace fbv
