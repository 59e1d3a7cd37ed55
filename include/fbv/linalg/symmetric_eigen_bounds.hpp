// Rigorous bounds on the extreme eigenvalues of EVERY symmetric matrix in an interval matrix
// (only the lower triangle is read: a symmetric interval matrix). Upper bounds on lambda_max are
// proven by an interval Cholesky of mu*I - [A] (success proves mu*I - S positive definite for
// every symmetric S in [A]); candidates come from the midpoint's floating-point eigenvalues plus
// the spectral radius of the radius matrix (Weyl), then tightened by bisection. Gershgorin's
// bound, proven directly in upward arithmetic, is the fallback. Lower bounds on lambda_max (and
// upper bounds on lambda_min) come from interval Rayleigh quotients with the midpoint's
// eigenvectors: they hold for every member, so they are attained-value witnesses at points.
#pragma once

#include "fbv/core/eigen.hpp"
#include "fbv/core/interval.hpp"

namespace fbv {

// True only if every symmetric matrix in [a] is positive definite.
bool certainly_positive_definite(const IntervalMatrixX& a);

// For every symmetric S in [a]:  max_lower <= lambda_max(S) <= max_upper
//                                 min_lower <= lambda_min(S) <= min_upper
struct EigenvalueBounds {
  double max_lower, max_upper;
  double min_lower, min_upper;
};

// `tightening_steps` bisection steps refine each proven bound towards the estimate.
EigenvalueBounds symmetric_eigenvalue_bounds(const IntervalMatrixX& a, int tightening_steps = 4);

// (M + M^T) / 2, enclosed.
IntervalMatrixX symmetric_part(const IntervalMatrixX& m);

}  // namespace fbv
