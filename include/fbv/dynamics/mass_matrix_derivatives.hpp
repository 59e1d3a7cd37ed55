// ∂H/∂q by forward-mode differentiation of the CRBA, and the Christoffel symbols built on it.
#pragma once

#include <vector>

#include "fbv/core/dual.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/derivatives.hpp"

namespace fbv {

// dH[k] = ∂H/∂q_k at q (N: the Dual gradient size, fixed = nq or Eigen::Dynamic); symmetric
// like H. On an interval box each encloses ∂H/∂q_k at every point.
template <int N = Eigen::Dynamic, class M, class S>
std::vector<MatrixX<S>> mass_matrix_derivatives(const ModelTpl<M>& model, const VectorX<S>& q) {
  DataTpl<Dual<S, N>> data(model);
  const MatrixX<Dual<S, N>>& H = mass_matrix(model, data, seed_variables<N>(q));
  const int n = model.nq();
  std::vector<MatrixX<S>> dH(n, MatrixX<S>(n, n));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) dH[k](i, j) = partial_derivative(H(i, j), k);
  return dH;
}

// Christoffel symbols of the first kind, gamma[i](j, k) = ½(∂H_ij/∂q_k + ∂H_ik/∂q_j − ∂H_jk/∂q_i),
// from dH = mass_matrix_derivatives: (C(q, qd) qd)_i = qdᵀ gamma[i] qd, and C_ij = Σ_k
// gamma[i](j, k) qd_k makes Ḣ − 2C skew-symmetric. Each gamma[i] is symmetric.
template <class S>
std::vector<MatrixX<S>> christoffel_symbols(const std::vector<MatrixX<S>>& dH) {
  const int n = static_cast<int>(dH.size());
  std::vector<MatrixX<S>> gamma(n, MatrixX<S>(n, n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = j; k < n; ++k)
        gamma[i](j, k) = gamma[i](k, j) = (dH[k](i, j) + dH[j](i, k) - dH[i](j, k)) * S(0.5);
  return gamma;
}

}  // namespace fbv
