#include "fbv/core/affine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fbv {
namespace {

Interval abs_of(double x) { return Interval(std::fabs(x)); }

// x's linear part and error with centre 0: x - c exactly.
Affine deviation(const Affine& x) { return x - Affine(x.centre()); }

}  // namespace

double Affine::store(int slot, const Interval& v) {
  const double m = v.midpoint();
  (slot < 0 ? c_ : a_[slot]) = m;
  return v.lower() == v.upper() ? 0.0 : v.radius();
}

double Affine::linear_magnitude() const {
  Interval s(0.0);
  for (int k = 0; k < n_; ++k) s += abs_of(a_[k]);
  return s.upper();
}

Affine::Affine(const Interval& x) {
  if (!x.is_finite()) throw std::domain_error("fbv::Affine: an unbounded interval has no affine form");
  err_ = store(-1, x);
}

Affine Affine::from_terms(double centre, std::span<const double> coefficients, double error) {
  if (coefficients.size() > kMaxSymbols) throw std::invalid_argument("fbv::Affine: too many symbols");
  if (!(error >= 0.0)) throw std::invalid_argument("fbv::Affine: the error term must be >= 0");
  Affine x(centre);
  x.n_ = static_cast<int>(coefficients.size());
  std::copy(coefficients.begin(), coefficients.end(), x.a_.begin());
  x.err_ = error;
  return x;
}

Affine Affine::variable(const Interval& range, int k, int n) {
  if (n > kMaxSymbols || k < 0 || k >= n) throw std::invalid_argument("fbv::Affine: symbol out of range");
  if (!range.is_finite()) throw std::domain_error("fbv::Affine: an unbounded interval has no affine form");
  Affine x;
  x.n_ = n;
  x.c_ = range.midpoint();
  x.a_[k] = range.lower() == range.upper() ? 0.0 : range.radius();  // [c - r, c + r] contains range
  return x;
}

Interval Affine::range() const {
  const double spread = (Interval(linear_magnitude()) + Interval(err_)).upper();
  return Interval(c_) + Interval(-spread, spread);
}

Affine operator+(const Affine& x, const Affine& y) {
  Affine z;
  z.n_ = std::max(x.n_, y.n_);
  Interval err = Interval(x.err_) + Interval(y.err_) + Interval(z.store(-1, Interval(x.c_) + Interval(y.c_)));
  for (int k = 0; k < z.n_; ++k)
    err += Interval(z.store(k, Interval(x.coefficient(k)) + Interval(y.coefficient(k))));
  z.err_ = err.upper();
  return z;
}

Affine operator-(const Affine& x) {
  Affine z = x;
  z.c_ = -x.c_;
  for (int k = 0; k < z.n_; ++k) z.a_[k] = -x.a_[k];
  return z;
}

Affine operator-(const Affine& x, const Affine& y) { return x + (-y); }

// (cx + Lx + dx)(cy + Ly + dy) = cx cy + cx Ly + cy Lx + [cx dy + cy dx + (Lx + dx)(Ly + dy)],
// the bracket at most |cx| err_y + |cy| err_x + (|Lx| + err_x)(|Ly| + err_y).
Affine operator*(const Affine& x, const Affine& y) {
  Affine z;
  z.n_ = std::max(x.n_, y.n_);
  const Interval cx(x.c_), cy(y.c_);
  Interval err = abs_of(x.c_) * Interval(y.err_) + abs_of(y.c_) * Interval(x.err_) +
                 (Interval(x.linear_magnitude()) + Interval(x.err_)) * (Interval(y.linear_magnitude()) + Interval(y.err_));
  err += Interval(z.store(-1, cx * cy));
  for (int k = 0; k < z.n_; ++k)
    err += Interval(z.store(k, cx * Interval(y.coefficient(k)) + cy * Interval(x.coefficient(k))));
  z.err_ = err.upper();
  return z;
}

// (c + u)^2 = c^2 + 2 c L + 2 c d + u^2 with u = L + d, u^2 in [0, t^2], t = |L| + err: the
// square's half-range t^2 / 2 moves into the centre, the other half into err.
Affine sqr(const Affine& x) {
  Affine z;
  z.n_ = x.n_;
  const Interval c(x.c_), t = Interval(x.linear_magnitude()) + Interval(x.err_);
  const Interval half_square = sqr(t) * Interval(0.5);
  Interval err = Interval(2.0) * abs_of(x.c_) * Interval(x.err_) + Interval(half_square.upper());
  err += Interval(z.store(-1, sqr(c) + half_square));
  for (int k = 0; k < z.n_; ++k) err += Interval(z.store(k, Interval(2.0) * c * Interval(x.a_[k])));
  z.err_ = err.upper();
  return z;
}

// Taylor about the centre with Lagrange's remainder: for x = c + u over the range X,
//   sin x = sin c + cos c u - sin(xi) u^2 / 2,  cos x = cos c - sin c u - cos(xi) u^2 / 2,
// xi in X, u^2 in [0, t^2]. The remainders are intervals, each an Affine constant.
SinCosOf<Affine> sincos(const Affine& x) {
  const SinCos at_centre = sincos(Interval(x.c_));
  const SinCos over_range = sincos(x.range());
  const Interval t = Interval(x.linear_magnitude()) + Interval(x.err_);
  const Interval half_square = Interval(0.0, (sqr(t) * Interval(0.5)).upper());
  const Affine u = deviation(x);
  return {Affine(at_centre.sin) + Affine(at_centre.cos) * u - Affine(over_range.sin * half_square),
          Affine(at_centre.cos) - Affine(at_centre.sin) * u - Affine(over_range.cos * half_square)};
}

Affine sin(const Affine& x) { return sincos(x).sin; }
Affine cos(const Affine& x) { return sincos(x).cos; }

}  // namespace fbv
