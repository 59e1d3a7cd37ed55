// max_norm_g = max ||g_eff(x)|| and k_g >= max ||dg/dx||_2 over the domain. dg/dx is the
// Hessian of P_g, hence symmetric: its spectral norm is max(|lambda_min|, |lambda_max|).
#include "fbv/bnb/function_objective.hpp"
#include "fbv/constants/constants.hpp"
#include "fbv/constants/matrix_eigen_objective.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {

CertifiedConstant max_norm_g(const RobotModel& robot, const ConstantsOptions& options) {
  const ModelTpl<double> point_model = robot.rigid.cast<double>();
  const int n = robot.nq();
  // ||g||^2 is smooth where ||g|| is not (at g = 0), so the search runs on the square.
  auto squared_norm = [&](auto x) {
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
  auto objective = bnb::make_objective(squared_norm, n);
  bnb::Result r = bnb::maximize(objective, detail::full_domain(robot), detail::engine_options(options, "max_norm_g"));
  RoundingScope rounding;
  r.lower = sqrt(Interval(std::fmax(r.lower, 0.0))).lower();
  r.upper = sqrt(Interval(std::fmax(r.upper, 0.0))).upper();
  CertifiedConstant c = detail::from_result("max_norm_g", Sense::kSupremum, r, detail::coordinate_names(robot, false));
  c.note = "searched on ||g_eff||^2; bounds are square roots of its enclosure (cover bounds are of the square)";
  return c;
}

CertifiedConstant k_g(const RobotModel& robot, const ConstantsOptions& options) {
  const ModelTpl<double> point_model = robot.rigid.cast<double>();
  auto jacobian = [&](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    if constexpr (std::is_same_v<S, double>)
      return gravity_jacobian(point_model, x);
    else
      return gravity_jacobian(robot.rigid, x);
  };
  MatrixEigenObjective objective(jacobian, robot.nq(), EigenQuantity::kSpectralNorm);
  const bnb::Result r = bnb::maximize(objective, detail::full_domain(robot), detail::engine_options(options, "k_g"));
  return detail::from_result("k_g", Sense::kSupremum, r, detail::coordinate_names(robot, false));
}

}  // namespace fbv
