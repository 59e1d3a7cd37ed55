// Branch-and-bound objectives over the extreme eigenvalues of a symmetric-matrix function M(x)
// (H, the symmetric parts of K_s and B_s, dg/dx). On each box, M is enclosed by the natural
// extension intersected with the centred form M(c) + sum_k dM/dx_k(box) (x_k - c_k) (one dual
// pass gives both), and the eigenvalue bounds of symmetric_eigen_bounds.hpp are applied.
//
// `F` is a generic callable: template <class S> MatrixX<S> operator()(const VectorX<S>& x), used
// with S = double (estimates), Interval (the centre) and Dual<Interval> (box and derivatives).
// The matrix is symmetrised ((M + M^T) / 2) before its eigenvalues are bounded.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>

#include "fbv/bnb/maximize.hpp"
#include "fbv/core/dual.hpp"
#include "fbv/linalg/symmetric_eigen_bounds.hpp"
#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

enum class EigenQuantity {
  kLargest,       // lambda_max(M)
  kSmallest,      // lambda_min(M)
  kSpectralNorm,  // max(|lambda_min|, |lambda_max|)
};

// An optional feasibility test on boxes (e.g. ||x_p|| <= k_x): a box that certainly violates
// it is discarded; points that violate it are no witnesses.
using BoxConstraint = std::function<bool(const bnb::Box&)>;  // true: certainly infeasible

template <class F>
class MatrixEigenObjective : public bnb::Objective {
 public:
  MatrixEigenObjective(F f, int dimension, EigenQuantity q, BoxConstraint infeasible = {})
      : f_(std::move(f)), n_(dimension), quantity_(q), infeasible_(std::move(infeasible)) {}

  int dimension() const override { return n_; }

  bnb::Evaluation evaluate(const bnb::Box& box) const override {
    bnb::Evaluation e;
    if (infeasible_ && infeasible_(box)) {
      e.value = Interval::entire();
      e.infeasible = true;
      return e;
    }
    using D = Dual<Interval, Eigen::Dynamic>;
    VectorX<D> xd(n_);
    for (int i = 0; i < n_; ++i) xd[i] = D::variable(box[i], i, n_);
    const MatrixX<D> md = f_(xd);
    const auto c = bnb::midpoint(box);
    VectorX<Interval> xc(n_);
    for (int i = 0; i < n_; ++i) xc[i] = Interval(c[i]);
    const MatrixX<Interval> mc = f_(xc);

    const Eigen::Index m = md.rows();
    CentredMatrix cm{symmetric_part(mc), std::vector<IntervalMatrixX>(n_, IntervalMatrixX(m, m)), {},
                     IntervalMatrixX(m, m)};
    IntervalMatrixX natural(m, m);
    std::vector<double> sensitivity(n_, 0.0);
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j) {
        const D& entry = md(i, j);
        natural(i, j) = entry.value();
        for (int k = 0; k < n_; ++k) {
          cm.slopes[k](i, j) = entry.is_constant() ? Interval(0.0) : entry.gradient()[k];
          sensitivity[k] = std::fmax(sensitivity[k], cm.slopes[k](i, j).magnitude());
        }
      }
    cm.natural = symmetric_part(natural);
    for (int k = 0; k < n_; ++k) {
      cm.slopes[k] = symmetric_part(cm.slopes[k]);
      cm.offsets.push_back(box[k] - Interval(c[k]));
    }
    const EigenvalueBounds b = symmetric_eigenvalue_bounds(cm, 30);
    e.value = value_of(b);
    // The smear rule's gradient (any choice of side is sound): the bounded eigenvalue's
    // sensitivity when the eigen-bounds computed one, else the largest entry of dM/dx_k.
    for (int k = 0; k < n_; ++k) {
      double s = sensitivity[k];
      if (!b.min_sensitivity.empty())
        s = quantity_ == EigenQuantity::kSmallest  ? b.min_sensitivity[k]
            : quantity_ == EigenQuantity::kLargest ? b.max_sensitivity[k]
                                                   : std::fmax(b.min_sensitivity[k], b.max_sensitivity[k]);
      e.gradient.push_back(Interval(-s, s));
    }
    return e;
  }

  double estimate(std::span<const double> x) const override {
    if (infeasible_) {
      bnb::Box point = bnb::point_box(x);
      RoundingScope rounding;
      if (infeasible_(point)) return std::numeric_limits<double>::quiet_NaN();  // never a better witness
    }
    VectorX<double> xv(n_);
    for (int i = 0; i < n_; ++i) xv[i] = x[i];
    const MatrixX<double> mat = f_(xv);
    const Eigen::MatrixXd sym = 0.5 * (mat + mat.transpose());
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym, Eigen::EigenvaluesOnly).eigenvalues();
    switch (quantity_) {
      case EigenQuantity::kLargest: return ev[ev.size() - 1];
      case EigenQuantity::kSmallest: return ev[0];
      case EigenQuantity::kSpectralNorm: return std::fmax(std::fabs(ev[0]), std::fabs(ev[ev.size() - 1]));
    }
    return 0;
  }

 private:
  Interval value_of(const EigenvalueBounds& b) const {
    switch (quantity_) {
      case EigenQuantity::kLargest: return Interval::raw(b.max_lower, b.max_upper);
      case EigenQuantity::kSmallest: return Interval::raw(b.min_lower, b.min_upper);
      case EigenQuantity::kSpectralNorm:
        // max(|l_min|, |l_max|) >= max(l_max, -l_min) for every member; bounded above by the
        // larger of the two proven sides.
        return Interval::raw(std::fmax(b.max_lower, -b.min_upper), std::fmax(b.max_upper, -b.min_lower));
    }
    return Interval::entire();
  }

  F f_;
  int n_;
  EigenQuantity quantity_;
  BoxConstraint infeasible_;
};

}  // namespace fbv
