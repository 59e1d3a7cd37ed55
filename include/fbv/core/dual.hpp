// Forward-mode dual numbers: a value and its gradient with respect to N variables (N fixed or
// Eigen::Dynamic). Over T = Interval, evaluating f on Dual<Interval> seeded on a box gives an
// enclosure of f and of its gradient (for nonsmooth abs/min/max: of Clarke's generalized
// gradient) at EVERY point of the box — what mean-value forms and monotonicity tests need.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <type_traits>

#include "fbv/core/eigen_traits.hpp"
#include "fbv/core/eigen.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/core/scalar.hpp"

namespace fbv {

// Run-time-sized gradients live on the stack (no allocation per operation) up to this size.
inline constexpr int kMaxDualVariables = 16;

template <class T, int N = Eigen::Dynamic>
class Dual {
 public:
  using Scalar = T;
  using Gradient = Eigen::Matrix<T, N, 1, 0, N == Eigen::Dynamic ? kMaxDualVariables : N, 1>;

  Dual() : Dual(T(0.0)) {}
  Dual(double v) : v_(T(v)) {  // NOLINT(google-explicit-constructor): constants
    zero_gradient();
  }
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  Dual(const T& v) : v_(v) {  // NOLINT(google-explicit-constructor)
    zero_gradient();
  }
  Dual(const T& v, Gradient d) : v_(v), d_(std::move(d)) {}

  // The i-th of n independent variables, with value v.
  static Dual variable(const T& v, int i, int n = N) {
    if (n > kMaxDualVariables) throw std::invalid_argument("fbv::Dual: more than kMaxDualVariables variables");
    Gradient d = Gradient::Zero(n);
    d[i] = T(1.0);
    return Dual(v, std::move(d));
  }

  const T& value() const { return v_; }
  // An empty gradient (dynamic size only) stands for zero: a constant.
  const Gradient& gradient() const { return d_; }
  bool is_constant() const { return d_.size() == 0; }

 private:
  void zero_gradient() {
    if constexpr (N != Eigen::Dynamic) d_.setZero();
  }
  T v_;
  Gradient d_;
};

namespace detail {

// a*da + b*db where an empty gradient is zero (constants of dynamic size).
template <class T, int N>
typename Dual<T, N>::Gradient combine(const T& a, const typename Dual<T, N>::Gradient& da,
                                      const T& b, const typename Dual<T, N>::Gradient& db) {
  if (da.size() == 0) return db * b;
  if (db.size() == 0) return da * a;
  return da * a + db * b;
}

// Chain rule for a unary function: value f, derivative df at the argument.
template <class T, int N>
Dual<T, N> chain(const Dual<T, N>& x, const T& f, const T& df) {
  return Dual<T, N>(f, x.gradient() * df);
}

}  // namespace detail

template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& x, const Dual<T, N>& y) {
  return Dual<T, N>(x.value() + y.value(), detail::combine<T, N>(T(1.0), x.gradient(), T(1.0), y.gradient()));
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& x, const Dual<T, N>& y) {
  return Dual<T, N>(x.value() - y.value(), detail::combine<T, N>(T(1.0), x.gradient(), T(-1.0), y.gradient()));
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& x) {
  return Dual<T, N>(-x.value(), -x.gradient());
}
template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& x) {
  return x;
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& x, const Dual<T, N>& y) {
  return Dual<T, N>(x.value() * y.value(),
                    detail::combine<T, N>(y.value(), x.gradient(), x.value(), y.gradient()));
}
// d(x/y) = (dx - (x/y) dy) / y: the quotient form keeps the interval dependency small.
template <class T, int N>
Dual<T, N> operator/(const Dual<T, N>& x, const Dual<T, N>& y) {
  const T q = x.value() / y.value();
  const T inv = T(1.0) / y.value();
  return Dual<T, N>(q, detail::combine<T, N>(inv, x.gradient(), -(q * inv), y.gradient()));
}
// Mixed operations with a scalar of the value type (a double converts to it).
template <class T, int N>
Dual<T, N> operator+(const Dual<T, N>& x, const std::type_identity_t<T>& c) {
  return Dual<T, N>(x.value() + c, x.gradient());
}
template <class T, int N>
Dual<T, N> operator+(const std::type_identity_t<T>& c, const Dual<T, N>& x) {
  return x + c;
}
template <class T, int N>
Dual<T, N> operator-(const Dual<T, N>& x, const std::type_identity_t<T>& c) {
  return Dual<T, N>(x.value() - c, x.gradient());
}
template <class T, int N>
Dual<T, N> operator-(const std::type_identity_t<T>& c, const Dual<T, N>& x) {
  return Dual<T, N>(c - x.value(), -x.gradient());
}
template <class T, int N>
Dual<T, N> operator*(const Dual<T, N>& x, const std::type_identity_t<T>& c) {
  return Dual<T, N>(x.value() * c, x.gradient() * c);
}
template <class T, int N>
Dual<T, N> operator*(const std::type_identity_t<T>& c, const Dual<T, N>& x) {
  return x * c;
}
template <class T, int N>
Dual<T, N> operator/(const Dual<T, N>& x, const std::type_identity_t<T>& c) {
  return Dual<T, N>(x.value() / c, x.gradient() / c);
}
template <class T, int N>
Dual<T, N> operator/(const std::type_identity_t<T>& c, const Dual<T, N>& x) {
  return Dual<T, N>(c) / x;
}

template <class T, int N>
Dual<T, N>& operator+=(Dual<T, N>& x, const Dual<T, N>& y) { return x = x + y; }
template <class T, int N>
Dual<T, N>& operator-=(Dual<T, N>& x, const Dual<T, N>& y) { return x = x - y; }
template <class T, int N>
Dual<T, N>& operator*=(Dual<T, N>& x, const Dual<T, N>& y) { return x = x * y; }
template <class T, int N>
Dual<T, N>& operator/=(Dual<T, N>& x, const Dual<T, N>& y) { return x = x / y; }

template <class T, int N>
Dual<T, N> sqr(const Dual<T, N>& x) {
  return detail::chain(x, sqr(x.value()), T(2.0) * x.value());
}
template <class T, int N>
Dual<T, N> pow(const Dual<T, N>& x, int n) {
  if (n == 0) return Dual<T, N>(T(1.0));
  return detail::chain(x, pow(x.value(), n), T(double(n)) * pow(x.value(), n - 1));
}
template <class T, int N>
Dual<T, N> sqrt(const Dual<T, N>& x) {
  const T r = sqrt(x.value());
  return detail::chain(x, r, T(1.0) / (T(2.0) * r));
}
template <class T, int N>
Dual<T, N> exp(const Dual<T, N>& x) {
  const T e = exp(x.value());
  return detail::chain(x, e, e);
}
template <class T, int N>
Dual<T, N> log(const Dual<T, N>& x) {
  return detail::chain(x, log(x.value()), T(1.0) / x.value());
}
template <class T, int N>
Dual<T, N> sin(const Dual<T, N>& x) {
  const auto sc = sincos(x.value());
  return detail::chain(x, sc.sin, sc.cos);
}
template <class T, int N>
Dual<T, N> cos(const Dual<T, N>& x) {
  const auto sc = sincos(x.value());
  return detail::chain(x, sc.cos, -sc.sin);
}
template <class T, int N>
SinCosOf<Dual<T, N>> sincos(const Dual<T, N>& x) {
  const auto sc = sincos(x.value());
  return {detail::chain(x, sc.sin, sc.cos), detail::chain(x, sc.cos, -sc.sin)};
}
template <class T, int N>
Dual<T, N> tan(const Dual<T, N>& x) {
  const T t = tan(x.value());
  return detail::chain(x, t, T(1.0) + sqr(t));
}

namespace detail {

// Kinks are decided on the innermost value of a possibly nested dual (Dual<Dual<Interval>>
// computes second derivatives): the branch is taken only where the comparison is certain over
// the whole box, on every level at once.
template <class T>
struct Innermost {
  using Type = T;
};
template <class T, int N>
struct Innermost<Dual<T, N>> {
  using Type = typename Innermost<T>::Type;
};
template <class T>
inline constexpr bool kOverIntervals = std::is_same_v<typename Innermost<T>::Type, Interval>;

inline const Interval& innermost(const Interval& x) { return x; }
template <class T, int N>
const Interval& innermost(const Dual<T, N>& x) {
  return innermost(x.value());
}

// A T whose every derivative is unbounded, shaped like `like` (an empty gradient stays empty:
// the quantity does not depend on those variables, so neither does anything derived from it).
inline Interval unbounded_like(const Interval&) { return Interval::entire(); }
template <class T, int N>
Dual<T, N> unbounded_like(const Dual<T, N>& like) {
  typename Dual<T, N>::Gradient d = like.gradient();
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = unbounded_like(d[i]);
  return Dual<T, N>(unbounded_like(like.value()), std::move(d));
}

// The derivative of |.| over a value v that may change sign: [-1, 1], and for a nested dual the
// derivative of that: sign(v)' dv = delta(v) dv, unbounded along every variable v moves with (a
// Dirac mass at the kink, so no finite enclosure holds across it) and exactly 0 along the
// others (an exactly zero enclosure of dv is 0 over the whole box).
inline Interval kink_slope(const Interval&) { return Interval(-1.0, 1.0); }
template <class T, int N>
Dual<T, N> kink_slope(const Dual<T, N>& v) {
  typename Dual<T, N>::Gradient d = v.gradient();
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (!(d[i] == T(0.0))) d[i] = unbounded_like(d[i]);
  return Dual<T, N>(kink_slope(v.value()), std::move(d));
}

// A derivative of min/max where the active branch may switch inside the box, s = x - y the
// switching function: the hull of both derivatives a, b (Clarke's gradient), and for a nested
// dual the derivative of that, which jumps across {s = 0}: unbounded along every variable s
// moves with, the hull again along the others.
inline Interval switch_hull(const Interval& a, const Interval& b, const Interval&) { return fbv::hull(a, b); }
template <class T, int N>
Dual<T, N> switch_hull(const Dual<T, N>& a, const Dual<T, N>& b, const Dual<T, N>& s) {
  const auto n = std::max({a.gradient().size(), b.gradient().size(), s.gradient().size()});
  typename Dual<T, N>::Gradient d(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const T ai = a.gradient().size() ? a.gradient()[i] : T(0.0), bi = b.gradient().size() ? b.gradient()[i] : T(0.0);
    const bool moves = s.gradient().size() && !(s.gradient()[i] == T(0.0));
    d[i] = moves ? unbounded_like(fbv::detail::switch_hull(ai, bi, s.value())) : switch_hull(ai, bi, s.value());
  }
  return Dual<T, N>(switch_hull(a.value(), b.value(), s.value()), std::move(d));
}

template <class T, int N>
typename Dual<T, N>::Gradient switch_hull_gradient(const typename Dual<T, N>::Gradient& a,
                                                   const typename Dual<T, N>::Gradient& b, const T& s) {
  const auto n = std::max(a.size(), b.size());
  typename Dual<T, N>::Gradient r(n);
  for (Eigen::Index i = 0; i < n; ++i) r[i] = switch_hull(a.size() ? a[i] : T(0.0), b.size() ? b[i] : T(0.0), s);
  return r;
}

}  // namespace detail

// |x|: where x may change sign on the box, the derivative is enclosed by [-1, 1] * dx (and the
// second derivative is unbounded). Over doubles (point estimates, no rigour) a branch is picked.
template <class T, int N>
Dual<T, N> abs(const Dual<T, N>& x) {
  if constexpr (detail::kOverIntervals<T>) {
    const Interval& v = detail::innermost(x);
    if (v.lower() >= 0.0 && v.upper() > 0.0) return x;
    if (v.upper() <= 0.0 && v.lower() < 0.0) return -x;
    return Dual<T, N>(abs(x.value()), x.gradient() * detail::kink_slope(x.value()));
  } else {
    return x.value() < T(0.0) ? -x : x;
  }
}

// min/max: where the order of x and y is not certain on the box, the gradient is the hull of
// both (an enclosure of Clarke's gradient, the convex hull of the active gradients).
template <class T, int N>
Dual<T, N> min(const Dual<T, N>& x, const Dual<T, N>& y) {
  if constexpr (detail::kOverIntervals<T>) {
    if (certainly_le(detail::innermost(x), detail::innermost(y))) return x;
    if (certainly_le(detail::innermost(y), detail::innermost(x))) return y;
    return Dual<T, N>(min(x.value(), y.value()),
                      detail::switch_hull_gradient<T, N>(x.gradient(), y.gradient(), x.value() - y.value()));
  } else {
    return y.value() < x.value() ? y : x;
  }
}
template <class T, int N>
Dual<T, N> max(const Dual<T, N>& x, const Dual<T, N>& y) {
  return -min(-x, -y);
}

// Relational operators on values, for Eigen (same "possibly" meaning as on Interval).
template <class T, int N>
bool operator<(const Dual<T, N>& x, const Dual<T, N>& y) { return x.value() < y.value(); }
template <class T, int N>
bool operator<=(const Dual<T, N>& x, const Dual<T, N>& y) { return x.value() <= y.value(); }
template <class T, int N>
bool operator>(const Dual<T, N>& x, const Dual<T, N>& y) { return x.value() > y.value(); }
template <class T, int N>
bool operator>=(const Dual<T, N>& x, const Dual<T, N>& y) { return x.value() >= y.value(); }

// Identity of value and gradient (an empty gradient is zero). Eigen skips exact zeros with
// it, which is then exact for derivatives too.
template <class T, int N>
bool operator==(const Dual<T, N>& x, const Dual<T, N>& y) {
  if (!(x.value() == y.value())) return false;
  const auto n = std::max(x.gradient().size(), y.gradient().size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const T a = x.gradient().size() ? x.gradient()[i] : T(0.0);
    const T b = y.gradient().size() ? y.gradient()[i] : T(0.0);
    if (!(a == b)) return false;
  }
  return true;
}
template <class T, int N>
bool operator!=(const Dual<T, N>& x, const Dual<T, N>& y) { return !(x == y); }
template <class T, int N>
Dual<T, N> imag(const Dual<T, N>&) { return Dual<T, N>(T(0.0)); }

template <class T, int N>
Dual<T, N> abs2(const Dual<T, N>& x) { return sqr(x); }
template <class T, int N>
const Dual<T, N>& real(const Dual<T, N>& x) { return x; }
template <class T, int N>
const Dual<T, N>& conj(const Dual<T, N>& x) { return x; }

}  // namespace fbv

namespace Eigen {
template <class T, int N>
struct NumTraits<fbv::Dual<T, N>> : fbv::RealNumTraits<fbv::Dual<T, N>, T, 1, 16, 32> {};
template <class T, int N, typename BinaryOp>
struct ScalarBinaryOpTraits<fbv::Dual<T, N>, double, BinaryOp> {
  using ReturnType = fbv::Dual<T, N>;
};
template <class T, int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, fbv::Dual<T, N>, BinaryOp> {
  using ReturnType = fbv::Dual<T, N>;
};
}  // namespace Eigen
