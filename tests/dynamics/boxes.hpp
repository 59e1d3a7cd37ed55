// Boxes of configurations for the interval tests, and comparisons of results on them.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "fbv/core/interval.hpp"
#include "fbv/model/rigid_body_model.hpp"
#include "random_model.hpp"

namespace fbv::test {

struct Box {
  Eigen::VectorXd lower, upper;

  VectorX<Interval> intervals() const {
    VectorX<Interval> x(lower.size());
    for (Eigen::Index i = 0; i < lower.size(); ++i) x[i] = Interval(lower[i], upper[i]);
    return x;
  }
  // Uniform inside, or (one time in ten) a vertex, where extrema of the true range often are.
  Eigen::VectorXd sample(RandomModelGenerator& gen) const {
    Eigen::VectorXd x(lower.size());
    const bool vertex = gen.chance(0.1);
    for (Eigen::Index i = 0; i < lower.size(); ++i)
      x[i] = vertex ? (gen.chance(0.5) ? lower[i] : upper[i]) : gen.uniform(lower[i], upper[i]);
    return x;
  }
  Box scaled(double factor) const {
    const Eigen::VectorXd center = (lower + upper) / 2, half = (upper - lower) / 2 * factor;
    return {center - half, center + half};
  }
};

// center ± radius with every radius log-uniform in [min_radius, max_radius].
inline Box random_box(RandomModelGenerator& gen, const Eigen::VectorXd& center, double min_radius,
                      double max_radius) {
  Box box{center, center};
  for (Eigen::Index i = 0; i < center.size(); ++i) {
    const double r = std::exp(gen.uniform(std::log(min_radius), std::log(max_radius)));
    box.lower[i] -= r;
    box.upper[i] += r;
  }
  return box;
}

// max |x − y| / max |y|: the relative error of x against a reference y.
template <class A, class B>
double relative_error(const Eigen::MatrixBase<A>& x, const Eigen::MatrixBase<B>& y) {
  return (x - y).cwiseAbs().maxCoeff() / std::max(y.cwiseAbs().maxCoeff(), 1e-300);
}

// Whether every entry of the double result x lies in the interval result enclosure, allowing for
// the round-to-nearest error of x itself: tolerance · max |x| (the enclosure is of the exact
// value, x is not exact).
template <class A>
bool encloses(const MatrixX<Interval>& enclosure, const Eigen::MatrixBase<A>& x,
              double tolerance = 1e-12) {
  const double slack = tolerance * std::max(1.0, x.cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      if (!(enclosure(i, j).lower() - slack <= x(i, j) &&
            x(i, j) <= enclosure(i, j).upper() + slack))
        return false;
  return true;
}

// Whether every entry of inner lies in outer (exactly: both are enclosures).
inline bool contains(const MatrixX<Interval>& outer, const MatrixX<Interval>& inner) {
  for (Eigen::Index i = 0; i < outer.rows(); ++i)
    for (Eigen::Index j = 0; j < outer.cols(); ++j)
      if (!outer(i, j).contains(inner(i, j))) return false;
  return true;
}

inline Eigen::MatrixXd widths(const MatrixX<Interval>& x) {
  return x.unaryExpr([](const Interval& e) { return e.width(); });
}

}  // namespace fbv::test
