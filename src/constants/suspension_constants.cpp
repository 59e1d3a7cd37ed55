// Suspension constants over the passive domain P (METHOD.md):
//   k_K = n_p * max over P and i, j, k of |dK_s,ij/dx_k|   (27), likewise k_B (28);
//   max_lambda_max_{K,B}_s over P, min_lambda_min_{K,B}_s over ||x_p|| <= k_x (48), (49),
// eigenvalues of the symmetric part (K + K^T)/2: quadratic forms see only that part.
#include "fbv/bnb/function_objective.hpp"
#include "fbv/constants/constants.hpp"
#include "fbv/constants/matrix_eigen_objective.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {
namespace {

enum class Matrix { kStiffness, kDamping };

template <class S>
MatrixX<S> suspension_matrix(const RobotModel& robot, Matrix which, const VectorX<S>& x_p) {
  return which == Matrix::kStiffness ? suspension_stiffness<S>(robot, x_p) : suspension_damping<S>(robot, x_p);
}

CertifiedConstant largest_partial(const RobotModel& robot, Matrix which, const std::string& name,
                                  const ConstantsOptions& options) {
  const int n = robot.n_passive;
  // max over i, j, k of |dM_ij/dx_k|, as one function: abs and max have sound kink rules.
  auto largest = [&robot, which, n](auto x) {
    using S = std::remove_const_t<typename decltype(x)::element_type>;
    using D = Dual<S, Eigen::Dynamic>;
    VectorX<D> xd(n);
    for (int i = 0; i < n; ++i) xd[i] = D::variable(x[i], i, n);
    const MatrixX<D> m = suspension_matrix<D>(robot, which, xd);
    S best(0.0);
    for (Eigen::Index i = 0; i < m.size(); ++i)
      for (int k = 0; k < n; ++k)
        if (!m(i).is_constant()) best = max(best, abs(m(i).gradient()[k]));
    return best;
  };
  auto objective = bnb::make_objective(largest, n);
  bnb::Result r = bnb::maximize(objective, detail::passive_domain(robot), detail::engine_options(options, name));
  RoundingScope rounding;
  const Interval np(static_cast<double>(n));
  r.lower = (Interval(r.lower) * np).lower();
  r.upper = (Interval(r.upper) * np).upper();
  CertifiedConstant c = detail::from_result(name, Sense::kSupremum, r, detail::coordinate_names(robot, true));
  c.note = "n_p x max |dM_ij/dx_k| (27)-(28); cover bounds are of the max before the n_p factor";
  return c;
}

CertifiedConstant suspension_eigenvalue(const RobotModel& robot, Matrix which, EigenQuantity quantity,
                                        const std::string& name, const ConstantsOptions& options,
                                        BoxConstraint infeasible = {}) {
  auto matrix = [&robot, which](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return suspension_matrix<S>(robot, which, x);
  };
  MatrixEigenObjective objective(matrix, robot.n_passive, quantity, std::move(infeasible));
  const auto names = detail::coordinate_names(robot, true);
  const auto engine = detail::engine_options(options, name);
  if (quantity == EigenQuantity::kLargest)
    return detail::from_result(name, Sense::kSupremum, bnb::maximize(objective, detail::passive_domain(robot), engine), names);
  return detail::from_result(name, Sense::kInfimum, bnb::minimize(objective, detail::passive_domain(robot), engine), names);
}

// Boxes whose every point has ||x_p|| > radius.
BoxConstraint outside_ball(double radius) {
  return [radius](const bnb::Box& box) {
    Interval s(0.0);
    for (const Interval& x : box) s += sqr(Interval(x.mignitude()));
    return certainly_gt(s, sqr(Interval(radius)));
  };
}


}  // namespace

CertifiedConstant k_K(const RobotModel& robot, const ConstantsOptions& options) {
  return largest_partial(robot, Matrix::kStiffness, "k_K", options);
}
CertifiedConstant k_B(const RobotModel& robot, const ConstantsOptions& options) {
  return largest_partial(robot, Matrix::kDamping, "k_B", options);
}
CertifiedConstant max_lambda_max_K_s(const RobotModel& robot, const ConstantsOptions& options) {
  return suspension_eigenvalue(robot, Matrix::kStiffness, EigenQuantity::kLargest, "max_lambda_max_K_s", options);
}
CertifiedConstant max_lambda_max_B_s(const RobotModel& robot, const ConstantsOptions& options) {
  return suspension_eigenvalue(robot, Matrix::kDamping, EigenQuantity::kLargest, "max_lambda_max_B_s", options);
}

namespace {

// The proof uses the ball of the proven k_x (the largest the exact k_x can be); the witness is
// searched in the ball of k_x's attained lower bound (the smallest it can be), so that the
// witness value bounds the exact infimum from above whatever k_x exactly is.
CertifiedConstant min_over_equilibrium_ball(const RobotModel& robot, Matrix which, const std::string& name,
                                            const Interval& k_x, const ConstantsOptions& options) {
  CertifiedConstant proof = suspension_eigenvalue(robot, which, EigenQuantity::kSmallest, name, options, outside_ball(k_x.upper()));
  const CertifiedConstant attained = suspension_eigenvalue(robot, which, EigenQuantity::kSmallest, name, options,
                                                           outside_ball(k_x.lower() * (1 - 1e-9)));
  proof.upper = std::fmin(proof.upper, attained.upper);
  proof.witness = attained.witness;
  proof.note = "proven over ||x_p|| <= " + std::to_string(k_x.upper()) + " (k_x upper); witness within ||x_p|| <= " +
               std::to_string(k_x.lower()) + " (k_x lower)";
  return proof;
}

}  // namespace

CertifiedConstant min_lambda_min_K_s(const RobotModel& robot, const Interval& k_x, const ConstantsOptions& options) {
  return min_over_equilibrium_ball(robot, Matrix::kStiffness, "min_lambda_min_K_s", k_x, options);
}
CertifiedConstant min_lambda_min_B_s(const RobotModel& robot, const Interval& k_x, const ConstantsOptions& options) {
  return min_over_equilibrium_ball(robot, Matrix::kDamping, "min_lambda_min_B_s", k_x, options);
}

}  // namespace fbv
