// Scalar-generic helpers so that algorithms templated on the scalar (double, Interval,
// Dual<...>) can be written once.
#pragma once

#include <cmath>

#include "fbv/core/interval.hpp"

namespace fbv {

inline double sqr(double x) { return x * x; }
inline SinCosOf<double> sincos(double x) {
  double s, c;
  ::sincos(x, &s, &c);
  return {s, c};
}
using std::abs;
using std::cos;
using std::exp;
using std::log;
using std::max;
using std::min;
using std::sin;
using std::sqrt;
using std::tan;
inline double pow(double x, int n) { return std::pow(x, n); }

}  // namespace fbv
