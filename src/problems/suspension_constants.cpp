// Suspension constants over the passive domain P (docs/method.md, docs/method.md):
//   k_K >= sup over P of ||DK_s(x)|| = sup over unit v of ||sum_k v_k dK_s/dx_k||_2, the full
//   (non-symmetric) matrix: what (35) needs, by the mean-value theorem along the segment from
//   x_p* to x_p; k_B the same for the symmetric part of B_s, which is all (38) sees. Searched
//   over P x {unit v} (v on the half sphere, in angles: v and -v give the same norm), with the
//   norm as lambda_max of the Jordan-Wielandt matrix [[0, M], [M^T, 0]];
//   k_K_paper, k_B_paper: the paper's (27)-(28), n_p * max |dM_ij/dx_k|, for comparison only:
//   they do not bound (35), (38) (erratum 9: K_s = k0 I + c (x_1 + x_2) 11^T has ||DK_s|| = 2 sqrt(2) c
//   against (27)'s 2c); no condition reads them;
//   max_lambda_max_{K,B}_s over P, min_lambda_min_{K,B}_s over ||x_p|| <= k_x (48), (49),
// eigenvalues of the symmetric part (K + K^T)/2: quadratic forms see only that part;
//   max_skew_{K,B}_s = max over P of ||(M - M^T)/2||_F / sqrt(2) >= ||.||_2: the suspension force -K_s x~_p is not a
// quadratic form, and in V-dot (31) the skew parts leave the cross term
// xd_p^T (alpha B_skew - K_skew) x~_p, which (26) omits; the conditions add it to k_K k_x.
#include <stdexcept>

#include "fbv/bnb/function_objective.hpp"
#include "fbv/problems/constant_problem.hpp"
#include "fbv/problems/matrix_eigen_objective.hpp"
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

// A unit vector of R^n from n - 1 angles (hyperspherical coordinates), over the half sphere
// v_1 >= 0: v_1 = cos t_1, v_2 = sin t_1 cos t_2, ..., v_n = sin t_1 ... sin t_{n-1}.
template <class S>
VectorX<S> half_sphere_point(const S* angles, int n) {
  VectorX<S> v(n);
  S product(1.0);
  for (int i = 0; i + 1 < n; ++i) {
    const auto sc = sincos(angles[i]);
    v[i] = product * sc.cos;
    product = product * sc.sin;
  }
  v[n - 1] = product;
  return v;
}

// The angles' box: t_1 in [-pi/2, pi/2] for n = 2; for n >= 3 t_1 in [0, pi/2], the middle ones
// in [0, pi], the last in [-pi, pi]. Double bounds just outside pi: the box covers the half
// sphere (a few directions twice, which is harmless).
bnb::Box half_sphere_angles(int n) {
  const double pi = Interval::pi().upper(), half = next_up(0.5 * pi);
  bnb::Box angles;
  if (n == 2) angles.push_back(Interval(-half, half));
  for (int i = 0; n >= 3 && i + 1 < n; ++i)
    angles.push_back(i == 0 ? Interval(0.0, half) : i + 2 < n ? Interval(0.0, pi) : Interval(-pi, pi));
  return angles;
}

// ||sum_k v_k dM/dx_k||_2 (of the symmetric part of the sum when `symmetric`), v on the half
// sphere: x = (x_p, angles). The norm is lambda_max of [[0, D], [D^T, 0]], whose eigenvalues are
// +-sigma_i(D): a symmetric-matrix function, so the eigenvalue objective bounds it.
std::unique_ptr<bnb::Objective> derivative_norm_objective(const RobotModel& robot, Matrix which, bool symmetric) {
  const int n = robot.n_passive;
  auto jordan_wielandt = [&robot, which, symmetric, n](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    using D = Dual<S, Eigen::Dynamic>;
    VectorX<D> xp(n);
    for (int i = 0; i < n; ++i) xp[i] = D::variable(x[i], i, n);
    const MatrixX<D> m = suspension_matrix<D>(robot, which, xp);
    const VectorX<S> v = half_sphere_point<S>(x.data() + n, n);
    MatrixX<S> d = MatrixX<S>::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (!m(i, j).is_constant())
          for (int k = 0; k < n; ++k) d(i, j) += v[k] * m(i, j).gradient()[k];
    if (symmetric) d = MatrixX<S>((d + d.transpose()) * S(0.5));
    MatrixX<S> jw = MatrixX<S>::Zero(2 * n, 2 * n);
    jw.topRightCorner(n, n) = d;
    jw.bottomLeftCorner(n, n) = d.transpose();
    return jw;
  };
  return std::make_unique<MatrixEigenObjective<decltype(jordan_wielandt)>>(std::move(jordan_wielandt), 2 * n - 1,
                                                                          EigenQuantity::kLargest);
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

ConstantProblem detail::suspension_problem(const RobotModel& robot, ConstantId id, double ball_radius) {
  using enum ConstantId;
  ConstantProblem p = problem_over(robot, id);
  const auto matrix_of = [id](ConstantId stiffness) { return id == stiffness ? Matrix::kStiffness : Matrix::kDamping; };
  switch (id) {
    case kKK:
    case kKB:
      p.objective = derivative_norm_objective(robot, matrix_of(kKK), id == kKB);
      for (const Interval& a : half_sphere_angles(robot.n_passive)) p.domain.push_back(a);
      for (int i = 1; i < robot.n_passive; ++i) p.coordinates.push_back("direction_angle_" + std::to_string(i));
      p.note = id == kKK ? "sup over P and unit v of ||sum_k v_k dK_s/dx_k||_2 (full matrix), bounds (35)"
                         : "sup over P and unit v of ||sym(sum_k v_k dB_s/dx_k)||_2, bounds (38)";
      break;
    case kKKPaper:
    case kKBPaper: {
      p.objective = largest_partial_objective(robot, matrix_of(kKKPaper));
      const Interval np(static_cast<double>(robot.n_passive));
      p.to_constant = [np](double v) { return Interval(v) * np; };
      p.note = "the paper's (27)-(28), n_p x max |dM_ij/dx_k|: for comparison only, NOT a bound of (35), (38) "
               "(erratum 9); cover bounds are of the max before the n_p factor";
      break;
    }
    case kMaxLambdaMaxKs:
    case kMaxLambdaMaxBs:
      p.objective = eigenvalue_objective(robot, matrix_of(kMaxLambdaMaxKs), EigenQuantity::kLargest);
      break;
    case kMaxSkewKs:
    case kMaxSkewBs:
      p.objective = skew_norm_objective(robot, matrix_of(kMaxSkewKs));
      p.to_constant = [](double v) { return sqrt(Interval(std::fmax(v, 0.0))); };
      p.note = "max ||(M - M^T)/2||_F / sqrt(2) >= its spectral norm; searched on the square (cover bounds are of the square)";
      break;
    case kMinLambdaMinKs:
    case kMinLambdaMinBs:
      p.objective = eigenvalue_objective(robot, matrix_of(kMinLambdaMinKs), EigenQuantity::kSmallest, outside_ball(ball_radius));
      break;
    default:
      throw std::invalid_argument(std::string("not a suspension constant: ") + to_string(id));
  }
  return p;
}

}  // namespace fbv
