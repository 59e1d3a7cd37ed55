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

// (M + M^T) / 2, enclosed.
IntervalMatrixX symmetric_part(const IntervalMatrixX& m);

}  // namespace fbv
