// max_norm_g = max ||g_eff(x)|| and k_g >= max ||dg/dx||_2 over the domain. dg/dx is the
// Hessian of P_g, hence symmetric: its spectral norm is max(|lambda_min|, |lambda_max|).
#include <stdexcept>

#include "fbv/bnb/function_objective.hpp"
#include "fbv/problems/constant_problem.hpp"
#include "fbv/problems/matrix_eigen_objective.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {
namespace {

std::unique_ptr<bnb::Objective> squared_norm_of_g(const RobotModel& robot) {
  const int n = robot.nq();
  // ||g||^2 is smooth where ||g|| is not (at g = 0), so the search runs on the square.
  auto squared_norm = [&robot, n, point_model = robot.rigid.cast<double>()](auto x) {
    using S = typename decltype(x)::element_type;
    using Scalar = std::remove_const_t<S>;
    VectorX<Scalar> v(n);
    for (int i = 0; i < n; ++i) v[i] = x[i];
    VectorX<Scalar> g;
    if constexpr (std::is_same_v<Scalar, double>)
      g = effective_gravity<Scalar>(robot, point_model, v);
    else
      g = effective_gravity<Scalar>(robot, robot.rigid, v);
    Scalar s(0.0);
    for (int i = 0; i < n; ++i) s += sqr(g[i]);
    return s;
  };
  return std::make_unique<bnb::FunctionObjective<decltype(squared_norm)>>(std::move(squared_norm), n);
}

std::unique_ptr<bnb::Objective> gravity_jacobian_norm(const RobotModel& robot) {
  auto jacobian = [&robot, point_model = robot.rigid.cast<double>()](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    if constexpr (std::is_same_v<S, double>)
      return gravity_jacobian(point_model, x);
    else
      return gravity_jacobian(robot.rigid, x);
  };
  return std::make_unique<MatrixEigenObjective<decltype(jacobian), MatrixForms::kAffine>>(std::move(jacobian), robot.nq(),
                                                                          EigenQuantity::kSpectralNorm);
}

}  // namespace

ConstantProblem detail::gravity_problem(const RobotModel& robot, ConstantId id) {
  ConstantProblem p = problem_over(robot, id);
  if (id == ConstantId::kMaxNormG) {
    p.objective = squared_norm_of_g(robot);
    p.to_constant = [](double v) { return sqrt(Interval(std::fmax(v, 0.0))); };
    p.note = "searched on ||g_eff||^2; bounds are square roots of its enclosure (cover bounds are of the square)";
  } else {
    p.objective = gravity_jacobian_norm(robot);
  }
  return p;
}

}  // namespace fbv
