// Lets fbv::Interval be an Eigen scalar: matrices of intervals support +, -, *, products and
// LLT. Eigen's LLT on intervals is an interval Cholesky: because `<=` means "possibly", a pivot
// that may be <= 0 stops it, so success proves every symmetric member positive definite.
#pragma once

#include <Eigen/Core>

#include "fbv/core/eigen_traits.hpp"
#include "fbv/core/interval.hpp"

namespace Eigen {

template <>
struct NumTraits<fbv::Interval> : fbv::RealNumTraits<fbv::Interval, double, 2, 8, 16> {};

}  // namespace Eigen

namespace fbv {

// Eigen looks these up by ADL (numext::abs2, real, conj, imag).
inline Interval abs2(const Interval& x) { return sqr(x); }
inline const Interval& real(const Interval& x) { return x; }
inline const Interval& conj(const Interval& x) { return x; }
inline Interval imag(const Interval&) { return Interval(0.0); }

template <int Rows, int Cols>
using IntervalMatrix = Eigen::Matrix<Interval, Rows, Cols>;
using IntervalMatrixX = Eigen::Matrix<Interval, Eigen::Dynamic, Eigen::Dynamic>;
using IntervalVectorX = Eigen::Matrix<Interval, Eigen::Dynamic, 1>;

}  // namespace fbv
