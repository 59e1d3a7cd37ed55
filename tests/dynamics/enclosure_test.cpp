// Interval dynamics on boxes: every sampled point's double result lies in the box's enclosure,
// and enclosures shrink at least linearly with the box.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>

#include "boxes.hpp"
#include "fbv/core/rounding.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/mass_matrix_derivatives.hpp"
#include "fbv/dynamics/potential_energy.hpp"
#include "fbv/dynamics/rnea.hpp"
#include "random_model.hpp"

namespace fbv::test {
namespace {

constexpr int kNq = 7;
constexpr int kModels = 10;
constexpr int kBoxesPerModel = 100;  // 1000 boxes per quantity
constexpr int kSamplesPerBox = 100;

// A quantity of (q, qd) as a list of matrices, evaluated on a double or an interval model.
struct Quantity {
  const char* name;
  std::function<std::vector<Eigen::MatrixXd>(const ModelTpl<double>&, const Eigen::VectorXd&,
                                             const Eigen::VectorXd&)>
      at_point;
  std::function<std::vector<MatrixX<Interval>>(const Model&, const VectorX<Interval>&,
                                               const VectorX<Interval>&)>
      on_box;
};

template <class S>
using Matrices = std::vector<MatrixX<S>>;

template <class M, class S>
Matrices<S> mass_matrix_of(const ModelTpl<M>& model, const VectorX<S>& q, const VectorX<S>&) {
  DataTpl<S> data(model);
  return {mass_matrix(model, data, q)};
}
template <class M, class S>
Matrices<S> gravity_of(const ModelTpl<M>& model, const VectorX<S>& q, const VectorX<S>&) {
  DataTpl<S> data(model);
  return {gravity_vector(model, data, q)};
}
template <class M, class S>
Matrices<S> gravity_jacobian_of(const ModelTpl<M>& model, const VectorX<S>& q, const VectorX<S>&) {
  return {gravity_jacobian(model, q)};
}
template <class M, class S>
Matrices<S> coriolis_of(const ModelTpl<M>& model, const VectorX<S>& q, const VectorX<S>& qd) {
  DataTpl<S> data(model);
  return {coriolis_times_velocity(model, data, q, qd)};
}
template <class M, class S>
Matrices<S> mass_matrix_derivatives_of(const ModelTpl<M>& model, const VectorX<S>& q,
                                       const VectorX<S>&) {
  return mass_matrix_derivatives<kNq>(model, q);
}

#define FBV_QUANTITY(name, f) \
  Quantity { name, f<double, double>, f<Interval, Interval> }
const std::vector<Quantity> kQuantities = {
    FBV_QUANTITY("H", mass_matrix_of),
    FBV_QUANTITY("g", gravity_of),
    FBV_QUANTITY("dg/dq", gravity_jacobian_of),
    FBV_QUANTITY("C(q,qd)qd", coriolis_of),
    FBV_QUANTITY("dH/dq", mass_matrix_derivatives_of),
};
#undef FBV_QUANTITY

std::vector<MatrixX<Interval>> on_box(const Quantity& quantity, const Model& model, const Box& q,
                                      const Box& qd) {
  RoundingScope rounding;
  return quantity.on_box(model, q.intervals(), qd.intervals());
}

class Enclosure : public ::testing::TestWithParam<Quantity> {};

// Half of the models have point constants, half small interval constants (relative radius
// 1e-9, sampled at their midpoints).
TEST_P(Enclosure, EverySampledPointLiesInTheBoxEnclosure) {
  const Quantity& quantity = GetParam();
  RandomModelGenerator gen(301);
  int failures = 0;
  for (int m = 0; m < kModels; ++m) {
    const Model model = gen.model({.nq = kNq, .constant_relative_radius = m % 2 ? 1e-9 : 0.0});
    const ModelTpl<double> point_model = model.cast<double>();
    for (int b = 0; b < kBoxesPerModel; ++b) {
      const Box q = random_box(gen, gen.vector(kNq, M_PI), 1e-4, 0.2);
      const Box qd = random_box(gen, gen.vector(kNq, 2.0), 1e-4, 0.2);
      const std::vector<MatrixX<Interval>> enclosure = on_box(quantity, model, q, qd);
      for (int s = 0; s < kSamplesPerBox; ++s) {
        const std::vector<Eigen::MatrixXd> value =
            quantity.at_point(point_model, q.sample(gen), qd.sample(gen));
        for (std::size_t k = 0; k < value.size(); ++k)
          if (!encloses(enclosure[k], value[k])) ++failures;
      }
      // Inclusion isotonicity, exactly: a point box's enclosure lies inside the box's.
      const Eigen::VectorXd q_point = q.sample(gen), qd_point = qd.sample(gen);
      const auto at_point = on_box(quantity, model, {q_point, q_point}, {qd_point, qd_point});
      for (std::size_t k = 0; k < at_point.size(); ++k)
        if (!contains(enclosure[k], at_point[k])) ++failures;
    }
  }
  EXPECT_EQ(failures, 0) << quantity.name;
}

// On small boxes the enclosure width is linear in the box width (or better): halving the box
// must about halve every entry's width. Point constants, so that no width is left at zero.
TEST_P(Enclosure, WidthShrinksLinearlyWithTheBox) {
  const Quantity& quantity = GetParam();
  RandomModelGenerator gen(302);
  double worst_ratio = 0.0;
  for (int m = 0; m < kModels; ++m) {
    const Model model = gen.model({.nq = kNq});
    for (int b = 0; b < 10; ++b) {
      const Box q = random_box(gen, gen.vector(kNq, M_PI), 1e-3, 1e-3);
      const Box qd = random_box(gen, gen.vector(kNq, 2.0), 1e-3, 1e-3);
      const auto wide = on_box(quantity, model, q, qd);
      const auto narrow = on_box(quantity, model, q.scaled(0.5), qd.scaled(0.5));
      for (std::size_t k = 0; k < wide.size(); ++k) {
        const Eigen::MatrixXd w = widths(wide[k]), w_half = widths(narrow[k]);
        const double significant = 1e-9 * std::max(1.0, w.maxCoeff());
        for (Eigen::Index i = 0; i < w.size(); ++i)
          if (w(i) > significant) worst_ratio = std::max(worst_ratio, w_half(i) / w(i));
      }
    }
  }
  std::cout << "[ width    ] " << quantity.name
            << ": worst width ratio for a box halved from radius 1e-3: " << worst_ratio << "\n";
  EXPECT_LT(worst_ratio, 0.55) << quantity.name;
}

INSTANTIATE_TEST_SUITE_P(Dynamics, Enclosure, ::testing::ValuesIn(kQuantities),
                         [](const ::testing::TestParamInfo<Quantity>& info) {
                           std::string name;
                           for (char c : std::string(info.param.name))
                             if (std::isalnum(static_cast<unsigned char>(c))) name += c;
                           return name;
                         });

// The composite-moment gravity encloses g more tightly than the RNEA, which rotates gravity
// into every body and every force back (the reason gravity_vector is not rnea(q, 0, 0)).
TEST(GravityEnclosure, CompositeMomentsAreTighterThanRnea) {
  RandomModelGenerator gen(303);
  double composite = 0.0, recursive = 0.0;
  for (int m = 0; m < kModels; ++m) {
    const Model model = gen.model({.nq = kNq});
    DataTpl<Interval> data(model);
    for (int b = 0; b < 20; ++b) {
      const Box q = random_box(gen, gen.vector(kNq, M_PI), 1e-3, 0.1);
      RoundingScope rounding;
      const VectorX<Interval> box = q.intervals(), zero = VectorX<Interval>::Zero(kNq);
      composite += widths(gravity_vector(model, data, box)).sum();
      recursive += widths(rnea(model, data, box, zero, zero)).sum();
    }
  }
  std::cout << "[ width    ] g: total width composite moments / RNEA: " << composite / recursive
            << "\n";
  EXPECT_LT(composite, recursive);
}

// Nested interval duals: the Hessian of P_g over a box encloses ∂g/∂q at its points, and
// differentiating on Dual<Interval> q keeps the values of the plain interval results (∂g/∂q up
// to rounding: Eigen may order a product's sums differently for the two scalar types).
TEST(NestedDualEnclosure, SecondDerivativesOnIntervalDuals) {
  using First = Dual<Interval, kNq>;
  using Second = Dual<First, kNq>;
  RandomModelGenerator gen(304);
  int failures = 0;
  for (int m = 0; m < kModels; ++m) {
    const Model model = gen.model({.nq = kNq});
    const ModelTpl<double> point_model = model.cast<double>();
    for (int b = 0; b < 3; ++b) {  // nested duals of size 7 carry 64 intervals per number
      const Box q = random_box(gen, gen.vector(kNq, M_PI), 1e-3, 0.1);
      MatrixX<Interval> hessian(kNq, kNq), jacobian_values(kNq, kNq), jacobian;
      std::vector<MatrixX<Interval>> dH, dH_values(kNq, MatrixX<Interval>(kNq, kNq));
      {
        RoundingScope rounding;
        const VectorX<Interval> box = q.intervals();
        DataTpl<Second> data(model);
        VectorX<Second> x(kNq);
        for (int k = 0; k < kNq; ++k)
          x[k] = Second(First::variable(box[k], k), Second::Gradient::Unit(k));
        const Second p = potential_energy(model, data, x);
        for (int i = 0; i < kNq; ++i)
          for (int k = 0; k < kNq; ++k) hessian(i, k) = p.gradient()[i].gradient()[k];
        const VectorX<First> first = seed_variables<kNq>(box);
        const MatrixX<First> jacobian_of_first = gravity_jacobian(model, first);
        const std::vector<MatrixX<First>> dH_of_first = mass_matrix_derivatives<kNq>(model, first);
        for (int i = 0; i < kNq; ++i)
          for (int k = 0; k < kNq; ++k) {
            jacobian_values(i, k) = jacobian_of_first(i, k).value();
            for (int j = 0; j < kNq; ++j) dH_values[k](i, j) = dH_of_first[k](i, j).value();
          }
        jacobian = gravity_jacobian(model, box);
        dH = mass_matrix_derivatives<kNq>(model, box);
      }
      for (int s = 0; s < kSamplesPerBox; ++s)
        if (!encloses(hessian, gravity_jacobian(point_model, q.sample(gen)))) ++failures;
      for (int i = 0; i < kNq; ++i)
        for (int k = 0; k < kNq; ++k) {
          const Interval& v = jacobian_values(i, k);
          const Interval& plain = jacobian(i, k);
          const double rounding = 1e-12 * std::fmax(v.magnitude(), 1.0);
          if (std::fabs(v.lower() - plain.lower()) > rounding || std::fabs(v.upper() - plain.upper()) > rounding) ++failures;
        }
      for (int k = 0; k < kNq; ++k)
        if (dH_values[k] != dH[k]) ++failures;
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace fbv::test
