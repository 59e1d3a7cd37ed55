// An Objective built from a scalar function written once, generically over the scalar:
//   auto f = [](std::span<const S> x) -> S { ... };   for S = double, Interval, Dual<Interval>.
// Its inclusion function combines, on each box:
//  * the natural extension and the mean-value (centred) form about the midpoint, intersected
//    (both enclose f on the box, so their intersection does; the centred form converges
//    quadratically as boxes shrink);
//  * monotonicity: along every side where the gradient enclosure has a certain sign, f's
//    extreme values lie on the corresponding faces, which are evaluated instead (this is
//    valid for both bounds, so the same enclosure serves maximisation and minimisation).
#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "fbv/bnb/objective.hpp"
#include "fbv/core/dual.hpp"

namespace fbv::bnb {

template <class F>
class FunctionObjective : public Objective {
 public:
  FunctionObjective(F f, int dimension) : f_(std::move(f)), n_(dimension) {}

  int dimension() const override { return n_; }

  double estimate(std::span<const double> x) const override { return f_(x); }

  Evaluation evaluate(const Box& box) const override {
    Evaluation e;
    Interval natural = enclose_with_gradient(box, e.gradient);
    e.value = centred(box, natural, e.gradient);

    Box lowest = box, highest = box;
    bool monotone = false;
    for (int i = 0; i < n_; ++i) {
      if (box[i].is_point()) continue;
      if (e.gradient[i].lower() > 0.0) {
        lowest[i] = Interval(box[i].lower()), highest[i] = Interval(box[i].upper()), monotone = true;
      } else if (e.gradient[i].upper() < 0.0) {
        lowest[i] = Interval(box[i].upper()), highest[i] = Interval(box[i].lower()), monotone = true;
      }
    }
    if (monotone) {
      const Interval lo = enclose(lowest), hi = enclose(highest);
      e.value = Interval::raw(std::fmax(e.value.lower(), lo.lower()), std::fmin(e.value.upper(), hi.upper()));
    }
    return e;
  }

 private:
  using D = Dual<Interval, Eigen::Dynamic>;

  // Natural extension of f and of its gradient on the box (one dual pass).
  Interval enclose_with_gradient(const Box& box, std::vector<Interval>& gradient) const {
    std::vector<D> x;
    x.reserve(n_);
    for (int i = 0; i < n_; ++i) x.push_back(D::variable(box[i], i, n_));
    const D y = f_(std::span<const D>(x));
    gradient.assign(n_, Interval(0.0));
    for (int i = 0; i < n_ && i < y.gradient().size(); ++i) gradient[i] = y.gradient()[i];
    return y.value();
  }

  Interval centred(const Box& box, const Interval& natural, const std::vector<Interval>& gradient) const {
    const std::vector<double> c = midpoint(box);
    const Box cb = point_box(c);
    Interval mv = f_(std::span<const Interval>(cb));
    for (int i = 0; i < n_; ++i) mv += gradient[i] * (box[i] - Interval(c[i]));
    const auto both = intersection(natural, mv);
    return both ? *both : natural;
  }

  // Natural and centred forms on a box, without monotonicity (used on faces).
  Interval enclose(const Box& box) const {
    std::vector<Interval> gradient;
    const Interval natural = enclose_with_gradient(box, gradient);
    return centred(box, natural, gradient);
  }

  F f_;
  int n_;
};

template <class F>
FunctionObjective<F> make_objective(F f, int dimension) {
  return FunctionObjective<F>(std::move(f), dimension);
}

}  // namespace fbv::bnb
