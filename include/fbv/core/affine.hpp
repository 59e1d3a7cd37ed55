// fbv::Affine: first-order affine forms with one accumulated error term (trusted core).
//
//   x = c + sum_k a_k e_k + d,   e in [-1, 1]^n (one symbol per coordinate of a box), |d| <= err.
//
// An Interval loses, at every operation, which coordinate a width came from; an affine form keeps
// the linear part exact, so sin(q)^2 + cos(q)^2, the rotations along a kinematic chain and the
// cancellations inside H(x) or dg/dx do not widen the result at first order. Every nonlinear
// operation (a product, sqr, sin, cos) and every rounding puts what it cannot represent linearly
// into err; new symbols are never created (Messine's AF1), so the size stays that of the box.
// Each coefficient is computed as an Interval (round-upward in force) and its radius moved into
// err: the code has no rounding argument of its own. The contract, tested against MPFR
// (tests/core/affine_oracle_test.cpp): for every point x of the box of the variables, the value
// of the function at x lies in c + sum_k a_k e_k(x) + [-err, err], e_k(x) = (x_k - c_k) / r_k.
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>

#include "fbv/core/eigen_traits.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/core/scalar.hpp"

namespace fbv {

class Affine {
 public:
  static constexpr int kMaxSymbols = 16;

  Affine(double x = 0.0) : c_(x) {}  // NOLINT(google-explicit-constructor): exact constants
  Affine(const Interval& x);         // NOLINT(google-explicit-constructor): c = midpoint, err = radius

  // c + sum_k coefficients[k] e_k + [-error, error], exactly (error >= 0).
  static Affine from_terms(double centre, std::span<const double> coefficients, double error);
  // The k-th of n coordinates ranging over `range`: x_k = c + r e_k with [c - r, c + r] ⊇ range.
  static Affine variable(const Interval& range, int k, int n);

  double centre() const { return c_; }
  double coefficient(int k) const { return k < n_ ? a_[k] : 0.0; }
  double error() const { return err_; }
  int symbols() const { return n_; }
  // Every value the form takes (the e_k and d independent).
  Interval range() const;

  friend Affine operator+(const Affine& x, const Affine& y);
  friend Affine operator-(const Affine& x, const Affine& y);
  friend Affine operator-(const Affine& x);
  friend Affine operator*(const Affine& x, const Affine& y);
  friend Affine sqr(const Affine& x);
  friend SinCosOf<Affine> sincos(const Affine& x);

  Affine& operator+=(const Affine& y) { return *this = *this + y; }
  Affine& operator-=(const Affine& y) { return *this = *this - y; }
  Affine& operator*=(const Affine& y) { return *this = *this * y; }

 private:
  // Stores v's midpoint as coefficient `slot` (-1: the centre) and returns v's radius bound.
  double store(int slot, const Interval& v);
  double linear_magnitude() const;  // sum_k |a_k|, rounded up

  double c_ = 0.0;
  std::array<double, kMaxSymbols> a_{};
  int n_ = 0;
  double err_ = 0.0;
};

Affine sqr(const Affine& x);
SinCosOf<Affine> sincos(const Affine& x);
Affine sin(const Affine& x);
Affine cos(const Affine& x);

// Eigen looks these up by ADL.
inline Affine abs2(const Affine& x) { return sqr(x); }
inline const Affine& real(const Affine& x) { return x; }
inline const Affine& conj(const Affine& x) { return x; }
inline Affine imag(const Affine&) { return Affine(0.0); }

}  // namespace fbv

namespace Eigen {

template <>
struct NumTraits<fbv::Affine> : fbv::RealNumTraits<fbv::Affine, double, 20, 40, 80> {};

}  // namespace Eigen
