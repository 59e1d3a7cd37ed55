#include "fbv/linalg/symmetric_eigen_bounds.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>

namespace fbv {
namespace {

// The proofs run in the (approximate) eigenbasis X of the midpoint matrix: for nonsingular X,
// mu*I - S is positive definite iff X^T (mu*I - S) X = mu*G - T is, with T = X^T S X and
// G = X^T X. T is nearly diagonal, so the interval Cholesky loses almost nothing to the
// dependency problem even when the spectrum spans many orders of magnitude (H of a rover).
struct Congruence {
  IntervalMatrixX t, g;  // enclosures of X^T [a] X and X^T X
};

Congruence congruence(const IntervalMatrixX& a, const Eigen::MatrixXd& x) {
  const Eigen::Index n = a.rows();
  IntervalMatrixX ax(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      Interval s(0.0);
      for (Eigen::Index k = 0; k < n; ++k) s += (i >= k ? a(i, k) : a(k, i)) * Interval(x(k, j));
      ax(i, j) = s;
    }
  Congruence c{IntervalMatrixX(n, n), IntervalMatrixX(n, n)};
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) {
      Interval t(0.0), g(0.0);
      for (Eigen::Index k = 0; k < n; ++k) {
        t += Interval(x(k, i)) * ax(k, j);
        g += Interval(x(k, i)) * Interval(x(k, j));
      }
      c.t(i, j) = c.t(j, i) = t;
      c.g(i, j) = c.g(j, i) = g;
    }
  return c;
}

// sign = +1: is mu*G - T positive definite (so lambda_max <= mu); sign = -1: is T - mu*G
// (so lambda_min >= mu).
bool proves(const Congruence& c, double mu, double sign) {
  const Eigen::Index n = c.t.rows();
  IntervalMatrixX b(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j) b(i, j) = b(j, i) = (Interval(mu) * c.g(i, j) - c.t(i, j)) * Interval(sign);
  return certainly_positive_definite(b);
}

// The least proven bound between `inner` (a value the eigenvalue attains) and `outer` (already
// proven, e.g. Gershgorin): the first candidate that passes, then bisection towards `inner`.
// sign = +1 bounds lambda_max from above, sign = -1 lambda_min from below.
double prove_bound(const Congruence& c, double candidate, double inner, double outer, double sign, int steps) {
  double proven = outer;
  const double scale = std::max({std::fabs(candidate), std::isfinite(outer) ? std::fabs(outer) : 0.0, 1e-300});
  // A matrix whose entries overflowed (an infinite `outer`, or an infinite `inner` from
  // entire Rayleigh quotients) gives no finite point between them: `proven` stands, never a
  // NaN inf - inf for a bound.
  for (double margin = 1e-15; margin < 1e-5; margin *= 100) {
    const double mu = candidate + sign * margin * scale;
    if (!std::isfinite(mu) || sign * (mu - proven) >= 0) break;
    if (proves(c, mu, sign)) {
      proven = mu;
      break;
    }
  }
  double lo = inner;
  for (int s = 0; s < steps; ++s) {
    const double mid = lo + 0.5 * (proven - lo);
    if (!std::isfinite(mid) || mid == lo || mid == proven) break;
    if (proves(c, mid, sign))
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

namespace {

struct Gershgorin {
  double upper = -INFINITY, lower = INFINITY;
};

// Gershgorin discs of [a] (lower triangle), proven in upward arithmetic; also its midpoint.
Gershgorin gershgorin(const IntervalMatrixX& a, Eigen::MatrixXd* centre = nullptr) {
  Gershgorin g;
  const Eigen::Index n = a.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    Interval off(0.0);
    for (Eigen::Index j = 0; j < n; ++j) {
      const Interval& e = i >= j ? a(i, j) : a(j, i);
      if (centre) (*centre)(i, j) = e.midpoint();
      if (j != i) off += Interval(e.magnitude());
    }
    g.upper = std::max(g.upper, (Interval(a(i, i).upper()) + off).upper());
    g.lower = std::min(g.lower, (Interval(a(i, i).lower()) - off).lower());
  }
  return g;
}

EigenvalueBounds bounds_from_congruence(const Congruence& c, const Gershgorin& outer, int steps) {
  const Eigen::Index n = c.t.rows();
  EigenvalueBounds b{};
  // Rayleigh quotients of the columns of X (the diagonal of T over that of G) hold for every
  // member: lambda_max >= max_i, lambda_min <= min_i.
  b.max_lower = -INFINITY, b.min_upper = INFINITY;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Interval q = c.t(i, i) / c.g(i, i);
    b.max_lower = std::max(b.max_lower, q.lower());
    b.min_upper = std::min(b.min_upper, q.upper());
  }
  // Candidates: Gershgorin discs of the nearly diagonal T.
  const Gershgorin t = gershgorin(c.t);
  b.max_upper = prove_bound(c, std::max(t.upper, b.max_lower), b.max_lower, outer.upper, 1.0, steps);
  b.min_lower = prove_bound(c, std::min(t.lower, b.min_upper), b.min_upper, outer.lower, -1.0, steps);
  return b;
}

std::optional<Eigen::MatrixXd> eigenvectors_of(const Eigen::MatrixXd& centre) {
  if (!centre.allFinite()) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(centre);
  if (es.info() != Eigen::Success) return std::nullopt;
  return es.eigenvectors();
}

EigenvalueBounds only(const Gershgorin& g) { return {-INFINITY, g.upper, g.lower, INFINITY, {}, {}}; }

}  // namespace

EigenvalueBounds symmetric_eigenvalue_bounds(const IntervalMatrixX& a, int tightening_steps) {
  require_upward_rounding();
  Eigen::MatrixXd centre(a.rows(), a.cols());
  const Gershgorin outer = gershgorin(a, &centre);
  const auto x = eigenvectors_of(centre);
  if (!x) return only(outer);
  return bounds_from_congruence(congruence(a, *x), outer, tightening_steps);
}

EigenvalueBounds symmetric_eigenvalue_bounds(const CentredMatrix& m, int tightening_steps) {
  require_upward_rounding();
  const Eigen::Index n = m.natural.rows();
  Eigen::MatrixXd centre(n, n);
  const Gershgorin outer = gershgorin(m.natural);
  gershgorin(m.centre, &centre);
  const auto x = eigenvectors_of(centre);
  if (!x) return only(outer);
  Congruence c = congruence(m.centre, *x);
  // row_sensitivity(k, i) = sum_j |(X^T S_k X)_ij|: how fast the i-th eigen-direction moves with x_k.
  Eigen::MatrixXd row_sensitivity = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m.slopes.size()), n);
  for (std::size_t k = 0; k < m.slopes.size(); ++k) {
    if (m.offsets[k].is_point() && m.offsets[k].lower() == 0.0) continue;
    const Congruence dk = congruence(m.slopes[k], *x);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        c.t(i, j) += dk.t(i, j) * m.offsets[k];
        row_sensitivity(static_cast<Eigen::Index>(k), i) += dk.t(i, j).magnitude();
      }
  }
  const Congruence natural = congruence(m.natural, *x);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      if (const auto both = intersection(c.t(i, j), natural.t(i, j))) c.t(i, j) = *both;
  EigenvalueBounds b = bounds_from_congruence(c, outer, tightening_steps);
  // Every eigen-direction whose Rayleigh quotient over the box can reach the extreme eigenvalue
  // counts (eigenvalues may cross inside the box): the fastest of them.
  b.min_sensitivity.assign(m.slopes.size(), 0.0);
  b.max_sensitivity.assign(m.slopes.size(), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Interval q = c.t(i, i) / c.g(i, i);
    for (std::size_t k = 0; k < m.slopes.size(); ++k) {
      const double r = row_sensitivity(static_cast<Eigen::Index>(k), i);
      if (q.lower() <= b.min_upper) b.min_sensitivity[k] = std::max(b.min_sensitivity[k], r);
      if (q.upper() >= b.max_lower) b.max_sensitivity[k] = std::max(b.max_sensitivity[k], r);
    }
  }
  return b;
}

std::optional<EigenvalueBounds> vertex_eigenvalue_bounds(const TaylorMatrix& m, EigenSide side, int max_vertices) {
  require_upward_rounding();
  std::vector<std::size_t> varying;
  for (std::size_t k = 0; k < m.gradient.size(); ++k) {
    const bool zero = std::all_of(m.gradient[k].data(), m.gradient[k].data() + m.gradient[k].size(),
                                  [](const Interval& e) { return e.is_point() && e.lower() == 0.0; });
    const bool fixed_at_centre = m.offsets[k].is_point() && m.offsets[k].lower() == 0.0;
    if (!zero && !fixed_at_centre) varying.push_back(k);
  }
  if (varying.size() >= 31 || (std::size_t{1} << varying.size()) > static_cast<std::size_t>(max_vertices)) return std::nullopt;
  const Eigen::Index n = m.centre.rows();
  Eigen::MatrixXd mid(n, n);
  gershgorin(m.centre, &mid);
  const auto x = eigenvectors_of(mid);
  if (!x) return std::nullopt;
  // Every term in the centre's eigenbasis, transformed before it is summed (as in the centred
  // form above): the remainder's terms keep the cancellations the eigen-directions see.
  const bool smallest = side == EigenSide::kSmallest;
  const Eigen::Index extreme_direction = smallest ? 0 : n - 1;  // X's columns ascend
  std::vector<double> sensitivity(m.gradient.size(), 0.0);
  const Congruence centre = congruence(m.centre, *x);
  IntervalMatrixX fixed = centre.t;
  for (std::size_t t = 0; t < m.remainder_terms.size(); ++t) {
    if (m.remainder_multipliers[t].is_point() && m.remainder_multipliers[t].lower() == 0.0) continue;
    const IntervalMatrixX term = congruence(m.remainder_terms[t], *x).t;
    fixed += term * m.remainder_multipliers[t];
    const double curvature = term(extreme_direction, extreme_direction).magnitude();
    const auto [k, l] = m.remainder_coordinates[t];
    sensitivity[k] += curvature * m.offsets[l].magnitude() * (k == l ? 2.0 : 1.0);
    if (l != k) sensitivity[l] += curvature * m.offsets[k].magnitude();
  }
  std::vector<IntervalMatrixX> slopes;
  for (std::size_t k : varying) {
    slopes.push_back(congruence(m.gradient[k], *x).t);
    sensitivity[k] += slopes.back()(extreme_direction, extreme_direction).magnitude();
  }

  const double sign = smallest ? -1.0 : 1.0;
  EigenvalueBounds out{-INFINITY, INFINITY, -INFINITY, INFINITY, {}, {}};
  (smallest ? out.min_sensitivity : out.max_sensitivity) = sensitivity;
  double extreme = smallest ? INFINITY : -INFINITY;
  // Vertices of the enclosure of the offsets contain the true offsets' box: a concave function's
  // minimum over the larger box is no larger.
  for (std::size_t v = 0; v < (std::size_t{1} << varying.size()); ++v) {
    Congruence c{fixed, centre.g};
    for (std::size_t b = 0; b < varying.size(); ++b) {
      const Interval& d = m.offsets[varying[b]];
      c.t += slopes[b] * Interval((v >> b) & 1 ? d.upper() : d.lower());
    }
    // The vertex's own extreme eigenvalue (of the midpoint, nearly diagonal in this basis) is
    // the first candidate: with a narrow remainder it proves at once, and exactly. Otherwise
    // Gershgorin's disc, then bisection towards it.
    Eigen::MatrixXd t_mid(n, n);
    gershgorin(c.t, &t_mid);
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(t_mid, Eigen::EigenvaluesOnly).eigenvalues();
    const double estimate = smallest ? ev[0] : ev[n - 1];
    double proven = prove_bound(c, estimate, estimate, sign * INFINITY, sign, 0);
    if (std::isinf(proven)) {
      const Gershgorin g = gershgorin(c.t);
      proven = prove_bound(c, smallest ? std::min(g.lower, estimate) : std::max(g.upper, estimate), estimate,
                           sign * INFINITY, sign, 8);
    }
    extreme = smallest ? std::min(extreme, proven) : std::max(extreme, proven);
    if (std::isinf(extreme)) break;  // a vertex without a proof: no bound
  }
  (smallest ? out.min_lower : out.max_upper) = extreme;
  return out;
}

}  // namespace fbv
