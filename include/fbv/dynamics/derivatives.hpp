// Forward-mode differentiation of the dynamics algorithms: q seeded as Dual variables, and
// partial derivatives read back. Over S = Interval seeded on a box, the derivatives enclose the
// true ones at every point of the box.
#pragma once

#include <stdexcept>

#include "fbv/core/dual.hpp"
#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

// q as N (or q.size(), for N = Eigen::Dynamic) independent variables.
template <int N, class S>
VectorX<Dual<S, N>> seed_variables(const VectorX<S>& q) {
  const int n = static_cast<int>(q.size());
  if (N != Eigen::Dynamic && N != n) throw std::invalid_argument("seed_variables: N != q.size()");
  VectorX<Dual<S, N>> x(n);
  for (int k = 0; k < n; ++k) x[k] = Dual<S, N>::variable(q[k], k, n);
  return x;
}

// ∂x/∂q_k (zero for a constant).
template <class S, int N>
S partial_derivative(const Dual<S, N>& x, int k) {
  return x.is_constant() ? S(0.0) : x.gradient()[k];
}

}  // namespace fbv
