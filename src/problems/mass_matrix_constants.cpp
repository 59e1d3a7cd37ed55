// lambda_max_H and lambda_min_H: extreme eigenvalues of H(x) over the domain.
#include "fbv/problems/constant_problem.hpp"
#include "fbv/problems/matrix_eigen_objective.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {

ConstantProblem detail::mass_matrix_problem(const RobotModel& robot, ConstantId id) {
  const bool largest = id == ConstantId::kLambdaMaxH;
  auto h = [&robot, point_model = robot.rigid.cast<double>()](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    if constexpr (std::is_same_v<S, double>)
      return mass_matrix_of<S>(point_model, x);
    else
      return mass_matrix_of<S>(robot.rigid, x);
  };
  using Objective = MatrixEigenObjective<decltype(h), MatrixForms::kCentredAndAffine>;
  // lambda_min(H) is flat (planar arm: 0.01542 to 0.01581 over the whole domain), so its lower
  // bound needs a fine cover of all of it: the second-order form's error (about 0.5 r^3 against
  // 0.2-0.7 r^2 first-order, boxes of half-width r) pays for its 4x dearer boxes on the planar
  // model (gap after 300 s on one thread: 9.9e-3 against 1.1e-1). With six coordinates a box
  // costs 16x more (49-component nested duals, 32 vertices) and the rover's bound is far worse
  // under any budget tried (60 s: -0.49 against -0.064), so larger models stay first-order.
  // lambda_max(H) is not flat and reaches its gap first-order.
  const int order = !largest && robot.nq() <= Objective::kMaxSecondOrderDimension ? 2 : 1;
  ConstantProblem p = problem_over(robot, id);
  p.objective = std::make_unique<Objective>(std::move(h), robot.nq(),
                                            largest ? EigenQuantity::kLargest : EigenQuantity::kSmallest, BoxConstraint{},
                                            order);
  return p;
}

}  // namespace fbv
