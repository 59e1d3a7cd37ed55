// ∂g/∂q, the Hessian of the potential energy, by forward-mode differentiation of gravity_vector.
#pragma once

#include <stdexcept>
#include <type_traits>

#include "fbv/core/dual.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/derivatives.hpp"
#include "fbv/dynamics/gravity.hpp"

namespace fbv {

// J(i, k) = ∂g_i/∂q_k at q (N: the Dual gradient size, fixed = nq or Eigen::Dynamic). On an
// interval box J encloses ∂g/∂q at every point. J(i, k) and J(k, i) come from different
// expressions (through the subtree moments or through gravity in the body frame) for the same
// symmetric entry, so on intervals both are replaced by their intersection; other scalars keep
// them as computed.
template <int N = Eigen::Dynamic, class M, class S>
MatrixX<S> gravity_jacobian(const ModelTpl<M>& model, const VectorX<S>& q) {
  DataTpl<Dual<S, N>> data(model);
  const VectorX<Dual<S, N>>& g = gravity_vector(model, data, seed_variables<N>(q));
  const int n = model.nq();
  MatrixX<S> jacobian(n, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) jacobian(i, k) = partial_derivative(g[i], k);
  if constexpr (std::is_same_v<S, Interval>) {
    for (int i = 0; i < n; ++i)
      for (int k = i + 1; k < n; ++k) {
        const auto common = intersection(jacobian(i, k), jacobian(k, i));
        if (!common) throw std::logic_error("gravity_jacobian: disjoint enclosures of one entry");
        jacobian(i, k) = jacobian(k, i) = *common;
      }
  }
  return jacobian;
}

}  // namespace fbv
