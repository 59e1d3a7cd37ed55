// Suspension constants over the passive domain P (METHOD.md):
//   k_K = n_p * max over P and i, j, k of |dK_s,ij/dx_k|   (27), likewise k_B (28);
//   max_lambda_max_{K,B}_s over P, min_lambda_min_{K,B}_s over ||x_p|| <= k_x (48), (49),
// eigenvalues of the symmetric part (K + K^T)/2: quadratic forms see only that part;
//   max_skew_{K,B}_s = max over P of ||(M - M^T)/2||_F / sqrt(2) >= ||.||_2: the suspension force -K_s x~_p is not a
// quadratic form, and in V-dot (31) the skew parts leave the cross term
// xd_p^T (alpha B_skew - K_skew) x~_p, which (26) omits; the conditions add it to k_K k_x.
#include <stdexcept>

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

// max over i, j, k of |dM_ij/dx_k|, as one function: abs and max have sound kink rules.
std::unique_ptr<bnb::Objective> largest_partial_objective(const RobotModel& robot, Matrix which) {
  const int n = robot.n_passive;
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
  return std::make_unique<bnb::FunctionObjective<decltype(largest)>>(std::move(largest), n);
}

// sum_{i<j} s_ij^2 = ||S||_F^2 / 2 for the skew part S of M: at least ||S||_2^2, because the
// singular values of a skew matrix come in pairs (equal for n_p <= 3). A smooth scalar, unlike
// lambda_max(S^T S), whose double eigenvalue makes eigen-bounds depend on the midpoints' basis
// (a certificate's replay under --exact must reproduce the bound).
std::unique_ptr<bnb::Objective> skew_norm_objective(const RobotModel& robot, Matrix which) {
  const int n = robot.n_passive;
  auto half_frobenius_sq = [&robot, which, n](auto x) {
    using S = std::remove_const_t<typename decltype(x)::element_type>;
    VectorX<S> xp(n);
    for (int i = 0; i < n; ++i) xp[i] = x[i];
    const MatrixX<S> m = suspension_matrix<S>(robot, which, xp);
    S sum(0.0);
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = i + 1; j < m.cols(); ++j) sum += sqr((m(i, j) - m(j, i)) * S(0.5));
    return sum;
  };
  return std::make_unique<bnb::FunctionObjective<decltype(half_frobenius_sq)>>(std::move(half_frobenius_sq), n);
}

std::unique_ptr<bnb::Objective> eigenvalue_objective(const RobotModel& robot, Matrix which, EigenQuantity quantity,
                                                     BoxConstraint infeasible = {}) {
  auto matrix = [&robot, which](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    return suspension_matrix<S>(robot, which, x);
  };
  return std::make_unique<MatrixEigenObjective<decltype(matrix)>>(std::move(matrix), robot.n_passive, quantity,
                                                                  std::move(infeasible));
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

ConstantProblem detail::suspension_problem(const RobotModel& robot, const std::string& name, double ball_radius) {
  const bool infimum = name == "min_lambda_min_K_s" || name == "min_lambda_min_B_s";
  ConstantProblem p = problem_over(robot, name, infimum ? Sense::kInfimum : Sense::kSupremum, true);
  if (name == "k_K" || name == "k_B") {
    p.objective = largest_partial_objective(robot, name == "k_K" ? Matrix::kStiffness : Matrix::kDamping);
    const Interval np(static_cast<double>(robot.n_passive));
    p.to_constant = [np](double v) { return Interval(v) * np; };
  } else if (name == "max_lambda_max_K_s" || name == "max_lambda_max_B_s") {
    p.objective = eigenvalue_objective(robot, name == "max_lambda_max_K_s" ? Matrix::kStiffness : Matrix::kDamping,
                                       EigenQuantity::kLargest);
  } else if (name == "max_skew_K_s" || name == "max_skew_B_s") {
    p.objective = skew_norm_objective(robot, name == "max_skew_K_s" ? Matrix::kStiffness : Matrix::kDamping);
    p.to_constant = [](double v) { return sqrt(Interval(std::fmax(v, 0.0))); };
  } else if (infimum) {
    p.objective = eigenvalue_objective(robot, name == "min_lambda_min_K_s" ? Matrix::kStiffness : Matrix::kDamping,
                                       EigenQuantity::kSmallest, outside_ball(ball_radius));
  } else {
    throw std::invalid_argument("unknown constant: " + name);
  }
  return p;
}

namespace {

CertifiedConstant largest_partial(const RobotModel& robot, const std::string& name, const ConstantsOptions& options) {
  CertifiedConstant c = detail::solve(constant_problem(robot, name), options);
  c.note = "n_p x max |dM_ij/dx_k| (27)-(28); cover bounds are of the max before the n_p factor";
  return c;
}

}  // namespace

CertifiedConstant k_K(const RobotModel& robot, const ConstantsOptions& options) {
  return largest_partial(robot, "k_K", options);
}
CertifiedConstant k_B(const RobotModel& robot, const ConstantsOptions& options) {
  return largest_partial(robot, "k_B", options);
}
CertifiedConstant max_lambda_max_K_s(const RobotModel& robot, const ConstantsOptions& options) {
  return detail::solve(constant_problem(robot, "max_lambda_max_K_s"), options);
}
CertifiedConstant max_lambda_max_B_s(const RobotModel& robot, const ConstantsOptions& options) {
  return detail::solve(constant_problem(robot, "max_lambda_max_B_s"), options);
}
CertifiedConstant max_skew(const RobotModel& robot, const std::string& name, const ConstantsOptions& options) {
  CertifiedConstant c = detail::solve(constant_problem(robot, name), options);
  c.note = "max ||(M - M^T)/2||_F / sqrt(2) >= its spectral norm; searched on the square (cover bounds are of the square)";
  return c;
}

namespace {

// The proof uses the ball of the proven k_x (the largest the exact k_x can be); the witness is
// searched in the ball of k_x's attained lower bound (the smallest it can be), so that the
// witness value bounds the exact infimum from above whatever k_x exactly is.
CertifiedConstant min_over_equilibrium_ball(const RobotModel& robot, const std::string& name, const Interval& k_x,
                                            const ConstantsOptions& options) {
  CertifiedConstant proof = detail::solve(constant_problem(robot, name, k_x.upper()), options);
  // No proven equilibrium (k_x.lower = -inf): the exact k_x may be 0, and so the ball {0}.
  const double witness_radius = std::fmax(k_x.lower(), 0.0) * (1 - 1e-9);
  const CertifiedConstant attained = detail::solve(constant_problem(robot, name, witness_radius), options);
  // The attained side is the witness value in the small ball only: the proof's own witness lies
  // in the ball of k_x.upper, possibly outside the exact ball, where lambda_min can be smaller
  // than the exact infimum (taking the smaller of the two made `upper` fall below it).
  proof.upper = attained.upper;
  proof.witness = attained.witness;
  proof.note = "proven over ||x_p|| <= " + std::to_string(k_x.upper()) + " (k_x upper); witness within ||x_p|| <= " +
               std::to_string(std::fmax(k_x.lower(), 0.0)) + " (k_x lower)";
  return proof;
}

}  // namespace

CertifiedConstant min_lambda_min_K_s(const RobotModel& robot, const Interval& k_x, const ConstantsOptions& options) {
  return min_over_equilibrium_ball(robot, "min_lambda_min_K_s", k_x, options);
}
CertifiedConstant min_lambda_min_B_s(const RobotModel& robot, const Interval& k_x, const ConstantsOptions& options) {
  return min_over_equilibrium_ball(robot, "min_lambda_min_B_s", k_x, options);
}

}  // namespace fbv
