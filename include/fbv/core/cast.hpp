// Conversions of model constants (held as Interval enclosures) to the scalar an algorithm runs
// on: double (midpoint: point evaluation, no rigour claimed), Interval (itself), Dual (a
// constant, zero gradient).
#pragma once

#include "fbv/core/dual.hpp"
#include "fbv/core/interval.hpp"

namespace fbv {

template <class To>
struct ScalarCast;

template <>
struct ScalarCast<double> {
  static double from(const Interval& x) { return x.midpoint(); }
};
template <>
struct ScalarCast<Interval> {
  static const Interval& from(const Interval& x) { return x; }
};
template <class T, int N>
struct ScalarCast<Dual<T, N>> {
  static Dual<T, N> from(const Interval& x) { return Dual<T, N>(ScalarCast<T>::from(x)); }
};

template <class To>
To scalar_cast(const Interval& x) {
  return ScalarCast<To>::from(x);
}

}  // namespace fbv
