#include "fbv/linalg/symmetric_eigen_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace fbv {
namespace {

// vᵀ S v / vᵀ v for every symmetric S in [a], reading only the lower triangle.
Interval rayleigh_quotient(const IntervalMatrixX& a, const Eigen::VectorXd& v) {
  Interval num(0.0), den(0.0);
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const Interval vi(v[i]);
    num += a(i, i) * sqr(vi);
    den += sqr(vi);
    for (Eigen::Index j = 0; j < i; ++j) num += Interval(2.0) * a(i, j) * vi * Interval(v[j]);
  }
  return num / den;
}

// [a] - shift * I, symmetric lower triangle; `sign` = -1 gives shift * I - [a].
IntervalMatrixX shifted(const IntervalMatrixX& a, double shift, double sign) {
  IntervalMatrixX b(a.rows(), a.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j <= i; ++j) {
      Interval e = a(i, j) * Interval(sign);
      if (i == j) e -= Interval(shift * sign);
      b(i, j) = e;
      b(j, i) = e;
    }
  return b;
}

// Largest `mu` we can prove: lambda_max(S) <= mu for all S in [a], starting from a candidate.
double prove_upper(const IntervalMatrixX& a, double candidate, double lower, double fallback, int steps) {
  double proven = fallback;
  const double scale = std::max({std::fabs(candidate), std::fabs(fallback), 1e-300});
  for (double margin = 1e-14; margin < 1e-6; margin *= 100) {
    const double mu = candidate + margin * scale;
    if (mu >= proven) break;
    if (certainly_positive_definite(shifted(a, mu, -1.0))) {
      proven = mu;
      break;
    }
  }
  double lo = lower;
  for (int s = 0; s < steps && lo < proven; ++s) {
    const double mid = lo + 0.5 * (proven - lo);
    if (mid <= lo || mid >= proven) break;
    if (certainly_positive_definite(shifted(a, mid, -1.0)))
      proven = mid;
    else
      lo = mid;
  }
  return proven;
}

}  // namespace

bool certainly_positive_definite(const IntervalMatrixX& a) {
  require_upward_rounding();
  const Eigen::Index n = a.rows();
  IntervalMatrixX l = IntervalMatrixX::Constant(n, n, Interval(0.0));
  for (Eigen::Index j = 0; j < n; ++j) {
    Interval pivot = a(j, j);
    for (Eigen::Index k = 0; k < j; ++k) pivot -= sqr(l(j, k));
    if (!(pivot.lower() > 0.0)) return false;
    l(j, j) = sqrt(pivot);
    for (Eigen::Index i = j + 1; i < n; ++i) {
      Interval s = a(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= l(i, k) * l(j, k);
      l(i, j) = s / l(j, j);
    }
  }
  return true;
}

IntervalMatrixX symmetric_part(const IntervalMatrixX& m) {
  IntervalMatrixX s(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) s(i, j) = (m(i, j) + m(j, i)) * Interval(0.5);
  return s;
}

EigenvalueBounds symmetric_eigenvalue_bounds(const IntervalMatrixX& a, int tightening_steps) {
  require_upward_rounding();
  const Eigen::Index n = a.rows();
  Eigen::MatrixXd centre(n, n);
  Interval radius_row_sum_max(0.0);
  // Gershgorin discs, proven in upward arithmetic.
  double gershgorin_upper = -INFINITY, gershgorin_lower = INFINITY;
  for (Eigen::Index i = 0; i < n; ++i) {
    Interval off(0.0), radius_sum(0.0);
    for (Eigen::Index j = 0; j < n; ++j) {
      const Interval& e = i >= j ? a(i, j) : a(j, i);
      centre(i, j) = e.midpoint();
      radius_sum += Interval(e.radius());
      if (j != i) off += Interval(e.magnitude());
    }
    radius_row_sum_max = max(radius_row_sum_max, radius_sum);
    gershgorin_upper = std::max(gershgorin_upper, (Interval(a(i, i).upper()) + off).upper());
    gershgorin_lower = std::min(gershgorin_lower, (Interval(a(i, i).lower()) - off).lower());
  }
  EigenvalueBounds b{};
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(centre);
  if (es.info() != Eigen::Success || !centre.allFinite()) {
    b.max_upper = gershgorin_upper, b.min_lower = gershgorin_lower;
    b.max_lower = -INFINITY, b.min_upper = INFINITY;
    return b;
  }
  b.max_lower = rayleigh_quotient(a, es.eigenvectors().col(n - 1)).lower();
  b.min_upper = rayleigh_quotient(a, es.eigenvectors().col(0)).upper();
  // Weyl: |lambda(S) - lambda(centre)| <= ||S - centre||_2 <= max row sum of the radii.
  const double spread = radius_row_sum_max.upper();
  b.max_upper = prove_upper(a, es.eigenvalues()[n - 1] + spread, b.max_lower, gershgorin_upper, tightening_steps);
  // lambda_min([a]) = -lambda_max(-[a]).
  const IntervalMatrixX negated = shifted(a, 0.0, -1.0);
  b.min_lower = -prove_upper(negated, -es.eigenvalues()[0] + spread, -b.min_upper, -gershgorin_lower, tightening_steps);
  return b;
}

}  // namespace fbv
