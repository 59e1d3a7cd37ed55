// Rigorous bounds on the extreme eigenvalues of EVERY symmetric matrix in an interval matrix
// (only the lower triangle is read: a symmetric interval matrix). Upper bounds on lambda_max are
// proven by an interval Cholesky of mu*I - [A] (success proves mu*I - S positive definite for
// every symmetric S in [A]), carried out after a congruence with the midpoint's approximate
// eigenvectors X (X^T (mu*I - S) X is nearly diagonal, so the interval Cholesky stays sharp);
// candidates come from Gershgorin discs of X^T [A] X, then are tightened by bisection.
// Gershgorin's bound on [A] itself, proven in upward arithmetic, is the fallback. Lower bounds on lambda_max (and
// upper bounds on lambda_min) come from interval Rayleigh quotients with the midpoint's
// eigenvectors: they hold for every member, so they are attained-value witnesses at points.
#pragma once

#include "fbv/core/eigen.hpp"
#include "fbv/core/interval.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace fbv {

// True only if every symmetric matrix in [a] is positive definite.
bool certainly_positive_definite(const IntervalMatrixX& a);

// For every symmetric S in [a]:  max_lower <= lambda_max(S) <= max_upper
//                                 min_lower <= lambda_min(S) <= min_upper
struct EigenvalueBounds {
  double max_lower, max_upper;
  double min_lower, min_upper;
  // CentredMatrix only: per coordinate k, how fast the extreme eigenvalue can move with x_k:
  // the largest sum_j |(X^T S_k X)_ij| over the centre's eigen-directions i whose Rayleigh
  // quotient over the box reaches the extreme (S_k encloses dM/dx_k). Times the box's width it
  // says how much of the bound's width x_k causes, for a bisection rule: the largest entry of
  // dM/dx_k would point at entries the eigenvalue does not see.
  std::vector<double> min_sensitivity, max_sensitivity;
};

// `tightening_steps` bisection steps refine each proven bound towards the estimate.
EigenvalueBounds symmetric_eigenvalue_bounds(const IntervalMatrixX& a, int tightening_steps = 4);

// A matrix function on a box in centred form: M(x) in centre + sum_k slopes[k] * offsets[k]
// (slopes enclosing dM/dx_k over the box, offsets = box_k - c_k) and in `natural`, for every x
// in the box; all symmetric (lower triangles read). The congruence with the eigenvectors of
// the centre is applied to each term before the intervals are summed, so cancellations that
// the eigen-directions see (e.g. H22 - 2 H23 + H33 of a nearly singular H) are not lost: the
// width in those directions shrinks quadratically with the box.
struct CentredMatrix {
  IntervalMatrixX centre;
  std::vector<IntervalMatrixX> slopes;
  std::vector<Interval> offsets;
  IntervalMatrixX natural;
};
EigenvalueBounds symmetric_eigenvalue_bounds(const CentredMatrix& m, int tightening_steps = 4);

// The second-order Taylor form of a symmetric M on a box: M(x) = centre + sum_k gradient[k] d_k
// + R(x) with d = x - c in `offsets`, for every x in the box.
struct TaylorMatrix {
  IntervalMatrixX centre;
  std::vector<IntervalMatrixX> gradient;
  std::vector<Interval> offsets;
  // R(x) in sum_t remainder_terms[t] * remainder_multipliers[t] (Hessian blocks times the
  // offsets' products), kept apart so that each is transformed into the eigenbasis alone.
  std::vector<IntervalMatrixX> remainder_terms;
  std::vector<Interval> remainder_multipliers;
  std::vector<std::pair<std::size_t, std::size_t>> remainder_coordinates;  // (k, l): the Hessian block's
};

enum class EigenSide { kSmallest, kLargest };

// For each R in [R], lambda_min(A(d) + R) is concave in d (a minimum of functions linear in d,
// A(d) = centre + sum_k gradient[k] d_k), and so is its minimum over [R]; lambda_max is convex.
// Over the box of offsets their extremes are therefore at its vertices:
//   lambda_min(M(x)) >= min over vertices v of (the proven lambda_min lower bound of A_v + R, any R in [R]),
// likewise lambda_max. The linear variation costs nothing, however close the eigenvalues are
// (bounding M's enclosure at once loses |first-order off-diagonal|^2 / gap, decorrelated): only
// the remainder's width is lost, and its large entries in directions of large eigenvalues only
// through the congruence's Schur complements.
// Returns the proven side (min_lower or max_upper; the other fields are infinite) and that
// side's sensitivity per coordinate k: |dλ/dx_k| at the centre plus the curvature terms times the
// offsets, as seen from the centre's extreme eigen-direction (what bisecting x_k can gain), or nothing
// when the box has more than max_vertices vertices (coordinates with a zero gradient or a
// an offset of exactly zero do not count).
std::optional<EigenvalueBounds> vertex_eigenvalue_bounds(const TaylorMatrix& m, EigenSide side, int max_vertices = 256);

// (M + M^T) / 2, enclosed.
IntervalMatrixX symmetric_part(const IntervalMatrixX& m);

}  // namespace fbv
