// Branch-and-bound objectives over the extreme eigenvalues of a symmetric-matrix function M(x)
// (H, the symmetric parts of K_s and B_s, dg/dx). On each box, M is enclosed by the natural
// extension intersected with the centred form M(c) + sum_k dM/dx_k(box) (x_k - c_k) (one dual
// pass gives both), and the eigenvalue bounds of symmetric_eigen_bounds.hpp are applied. The
// objective's MatrixForms, fixed per objective (the same inputs and budget give the same cover),
// say which enclosures of M every box uses: that centred form, M's affine form over the box
// (fbv/core/affine.hpp), or both intersected.
//
// `F` is a generic callable: template <class S> MatrixX<S> operator()(const VectorX<S>& x), used
// with S = double (estimates), Interval (the centre and the natural extension), Dual<Interval>
// (box and derivatives) and, with an affine form, Affine. The matrix is symmetrised
// ((M + M^T) / 2) before its eigenvalues are bounded.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "fbv/bnb/objective.hpp"
#include "fbv/core/affine.hpp"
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

// kCentredAndAffine pays where the centred form's interval slopes, congruenced into the centre's
// eigenbasis, see cancellations that the affine form's error term smears over every direction
// (the flat lambda_min of H). kAffine drops the dual pass and the centred form's eigenvalue
// bounds: about 1.7x the boxes per second where they add little (docs/method.md).
enum class MatrixForms { kCentred, kCentredAndAffine, kAffine };

template <class F, MatrixForms kForms = MatrixForms::kCentred>
class MatrixEigenObjective : public bnb::Objective {
 public:
  // taylor_order 2 adds the second-order Taylor form (one nested dual pass over the box and a
  // first-order one at the centre). Its remainder is the Hessian over the box times the offsets'
  // products: where the first-order form's error is the slopes' spurious width (dependency
  // across long kinematic chains) times the offsets, a second-order error, it becomes third
  // order, and a flat eigenvalue (lambda_min_H) is bounded with far fewer boxes. Only for
  // dimension <= kMaxSecondOrderDimension: the nested duals are instantiated for those sizes.
  static constexpr int kMaxSecondOrderDimension = 4;
  MatrixEigenObjective(F f, int dimension, EigenQuantity q, BoxConstraint infeasible = {}, int taylor_order = 1)
      : f_(std::move(f)), n_(dimension), quantity_(q), infeasible_(std::move(infeasible)), taylor_order_(taylor_order) {
    if (taylor_order_ >= 2 && kForms == MatrixForms::kAffine)
      throw std::invalid_argument("MatrixEigenObjective: the second-order form refines the centred one, which kAffine drops");
    if (taylor_order_ >= 2 && n_ > kMaxSecondOrderDimension)
      throw std::invalid_argument("MatrixEigenObjective: the second-order form needs dimension <= " +
                                  std::to_string(kMaxSecondOrderDimension));
  }

  int dimension() const override { return n_; }

  bnb::Evaluation evaluate(const bnb::Box& box) const override {
    bnb::Evaluation e;
    if (infeasible_ && infeasible_(box)) {
      e.value = Interval::entire();
      e.infeasible = true;
      return e;
    }
    if constexpr (kForms == MatrixForms::kAffine) return evaluate_affine(box);
    using D = Dual<Interval, Eigen::Dynamic>;
    const auto c = bnb::midpoint(box);
    MatrixX<D> md;
    std::optional<TaylorMatrix> taylor2;
    MatrixX<Interval> mc;
    if (taylor_order_ >= 2) {
      std::tie(md, taylor2) = second_order_form(box, c);
      mc = taylor2->centre;
    } else {
      VectorX<D> xd(n_);
      for (int i = 0; i < n_; ++i) xd[i] = D::variable(box[i], i, n_);
      md = f_(xd);
      VectorX<Interval> xc(n_);
      for (int i = 0; i < n_; ++i) xc[i] = Interval(c[i]);
      mc = f_(xc);
    }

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
    EigenvalueBounds b = symmetric_eigenvalue_bounds(cm, 30);
    if (taylor2) tighten_by_vertices(*taylor2, b);
    if constexpr (kForms == MatrixForms::kCentredAndAffine) tighten_by_affine_form(box, cm.natural, b);
    e.value = value_of(b);
    // The smear rule's gradient (any choice of side is sound): the bounded eigenvalue's
    // sensitivity when the eigen-bounds computed one, else the largest entry of dM/dx_k.
    for (int k = 0; k < n_; ++k) {
      const double s = b.min_sensitivity.empty() ? sensitivity[k] : sensitivity_of(b, k);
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

  // The affine form alone, intersected with the natural extension (one interval pass). Its
  // symbol e_k is x_k's offset over the box's radius r_k, so the bounded eigenvalue's
  // sensitivity to e_k over r_k is the smear rule's gradient in x_k.
  bnb::Evaluation evaluate_affine(const bnb::Box& box) const {
    VectorX<Interval> x(n_);
    for (int k = 0; k < n_; ++k) x[k] = box[k];
    const EigenvalueBounds b = affine_bounds(box, symmetric_part(f_(x)));
    bnb::Evaluation e;
    e.value = value_of(b);
    if (b.min_sensitivity.empty() && b.max_sensitivity.empty()) return e;  // no eigenbasis: widest side
    for (int k = 0; k < n_; ++k) {
      const double r = box[k].radius();
      const double s = r > 0 ? sensitivity_of(b, k) / r : 0.0;
      e.gradient.push_back(Interval(-s, s));
    }
    return e;
  }

  double sensitivity_of(const EigenvalueBounds& b, int k) const {
    switch (quantity_) {
      case EigenQuantity::kSmallest: return b.min_sensitivity[k];
      case EigenQuantity::kLargest: return b.max_sensitivity[k];
      case EigenQuantity::kSpectralNorm: return std::fmax(b.min_sensitivity[k], b.max_sensitivity[k]);
    }
    return 0;
  }

  // Both proven sides of the second-order bound (vertex_eigenvalue_bounds) narrow b's.
  // Bisection then follows the second-order form's sensitivities: the first-order slopes' widths
  // are mostly the dependency this form removes.
  void tighten_by_vertices(const TaylorMatrix& t, EigenvalueBounds& b) const {
    if (quantity_ != EigenQuantity::kLargest)
      if (const auto v = vertex_eigenvalue_bounds(t, EigenSide::kSmallest)) {
        b.min_lower = std::fmax(b.min_lower, v->min_lower);
        b.min_sensitivity = v->min_sensitivity;
      }
    if (quantity_ != EigenQuantity::kSmallest)
      if (const auto v = vertex_eigenvalue_bounds(t, EigenSide::kLargest)) {
        b.max_upper = std::fmin(b.max_upper, v->max_upper);
        b.max_sensitivity = v->max_sensitivity;
      }
  }

  // M over the box in affine arithmetic: M(x) = C + sum_k A_k e_k + E, e in [-1, 1]^n, |E_ij| <=
  // err_ij. The A_k are points where the centred form's slopes are intervals widened by the
  // kinematic chain's dependency (cos^2 + sin^2, the rotations of composite inertias); E enters
  // as one more slope with offset 1. Both outer sides of its eigenvalue bounds narrow b's.
  void tighten_by_affine_form(const bnb::Box& box, const IntervalMatrixX& natural, EigenvalueBounds& b) const {
    const EigenvalueBounds ab = affine_bounds(box, natural);
    b.min_lower = std::fmax(b.min_lower, ab.min_lower);
    b.max_upper = std::fmin(b.max_upper, ab.max_upper);
  }

  EigenvalueBounds affine_bounds(const bnb::Box& box, const IntervalMatrixX& natural) const {
    VectorX<Affine> x(n_);
    for (int k = 0; k < n_; ++k) x[k] = Affine::variable(box[k], k, n_);
    const MatrixX<Affine> a = f_(x);
    const Eigen::Index m = a.rows();
    CentredMatrix am{IntervalMatrixX(m, m), std::vector<IntervalMatrixX>(n_ + 1, IntervalMatrixX(m, m)),
                     std::vector<Interval>(n_, Interval(-1.0, 1.0)), natural};
    am.offsets.push_back(Interval(1.0));
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j) {
        const Affine& entry = a(i, j);
        am.centre(i, j) = Interval(entry.centre());
        for (int k = 0; k < n_; ++k) am.slopes[k](i, j) = Interval(entry.coefficient(k));
        am.slopes[n_](i, j) = Interval(-entry.error(), entry.error());
      }
    am.centre = symmetric_part(am.centre);
    for (auto& s : am.slopes) s = symmetric_part(s);
    return symmetric_eigenvalue_bounds(am, 30);
  }

  // M on the box as nested duals (its value and slopes over the box, for the first-order
  // form), and the second-order Taylor form about c, symmetrised:
  //   M(x) in M(c) + sum_k dM/dx_k(c) d_k + [sum_k H_kk d_k^2 / 2 + sum_{k<l} H_kl d_k d_l],
  // d = x - c, the Hessian H over the box (Lagrange remainder: its point lies in the box).
  // Nested duals of fixed size: a dynamic one carries 17 x 17 intervals whatever n is.
  std::pair<MatrixX<Dual<Interval, Eigen::Dynamic>>, TaylorMatrix> second_order_form(
      const bnb::Box& box, const std::vector<double>& c) const {
    static_assert(kMaxSecondOrderDimension == 4);
    switch (n_) {
      case 1: return second_order_form<1>(box, c);
      case 2: return second_order_form<2>(box, c);
      case 3: return second_order_form<3>(box, c);
      default: return second_order_form<4>(box, c);
    }
  }

  template <int N>
  std::pair<MatrixX<Dual<Interval, Eigen::Dynamic>>, TaylorMatrix> second_order_form(
      const bnb::Box& box, const std::vector<double>& c) const {
    using D = Dual<Interval, N>;
    using D2 = Dual<D, N>;
    VectorX<D2> x2(n_);
    for (int i = 0; i < n_; ++i) x2[i] = D2::variable(D::variable(box[i], i, n_), i, n_);
    const MatrixX<D2> m2 = f_(x2);
    VectorX<D> xc(n_);
    for (int i = 0; i < n_; ++i) xc[i] = D::variable(Interval(c[i]), i, n_);
    const MatrixX<D> m1 = f_(xc);

    const Eigen::Index m = m2.rows();
    using DynamicDual = Dual<Interval, Eigen::Dynamic>;
    MatrixX<DynamicDual> first(m, m);
    TaylorMatrix t{IntervalMatrixX(m, m), std::vector<IntervalMatrixX>(n_, IntervalMatrixX::Constant(m, m, Interval(0.0))),
                   {}, {}, {}, {}};
    for (int k = 0; k < n_; ++k) t.offsets.push_back(box[k] - Interval(c[k]));
    // Term (k, l), k <= l: H_kk / 2 times d_k^2, H_kl times d_k d_l.
    std::vector<IntervalMatrixX> hessian(n_ * n_, IntervalMatrixX::Constant(m, m, Interval(0.0)));
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j) {
        const D2& entry = m2(i, j);
        first(i, j) = DynamicDual(entry.value().value(), to_dynamic(entry.value()));
        t.centre(i, j) = m1(i, j).value();
        if (!m1(i, j).is_constant())
          for (int k = 0; k < n_; ++k) t.gradient[k](i, j) = m1(i, j).gradient()[k];
        if (entry.is_constant()) continue;
        for (int k = 0; k < n_; ++k) {
          const D& dk = entry.gradient()[k];
          if (dk.is_constant()) continue;
          hessian[k * n_ + k](i, j) = dk.gradient()[k] * Interval(0.5);
          for (int l = k + 1; l < n_; ++l) {
            // H_kl = H_lk: either enclosure holds, so their intersection does.
            Interval h = dk.gradient()[l];
            const D& dl = entry.gradient()[l];
            if (!dl.is_constant())
              if (const auto both = intersection(h, dl.gradient()[k])) h = *both;
            hessian[k * n_ + l](i, j) = h;
          }
        }
      }
    t.centre = symmetric_part(t.centre);
    for (auto& g : t.gradient) g = symmetric_part(g);
    for (int k = 0; k < n_; ++k)
      for (int l = k; l < n_; ++l) {
        t.remainder_terms.push_back(symmetric_part(hessian[k * n_ + l]));
        t.remainder_multipliers.push_back(k == l ? sqr(t.offsets[k]) : t.offsets[k] * t.offsets[l]);
        t.remainder_coordinates.emplace_back(k, l);
      }
    return {std::move(first), std::move(t)};
  }

  template <int N>
  typename Dual<Interval, Eigen::Dynamic>::Gradient to_dynamic(const Dual<Interval, N>& d) const {
    typename Dual<Interval, Eigen::Dynamic>::Gradient g(n_);
    for (int k = 0; k < n_; ++k) g[k] = d.is_constant() ? Interval(0.0) : d.gradient()[k];
    return g;
  }

  F f_;
  int n_;
  EigenQuantity quantity_;
  BoxConstraint infeasible_;
  int taylor_order_;
};

}  // namespace fbv
