// fbv::Interval — the closed interval type behind every bound fbverify reports (trusted core).
//
// A thin value type over boost::numeric::interval<double> with a hardened policy:
//  * arithmetic: Boost's rounded_arith_opp (both bounds computed in round-upward, the lower one
//    as -((-a) op b)); the rounding object's constructor verifies MXCSR on EVERY operation, so
//    interval code run outside a RoundingScope throws instead of returning a wrong bound;
//  * sqrt: not Boost's (it switches modes and GCC may reuse one result for both bounds:
//    docs/method.md, "Floating point"); the upper bound is sqrt rounded up, the lower bound the same value or its
//    predecessor, decided by an exact square test;
//  * sin, cos, tan, exp, log: dispatched through the ElementaryBackend in force (below); the
//    default one rests on glibc and kTranscendentalAssumption (interval.cpp);
//  * any NaN bound produced by an operation (inf - inf, division by [0, 0], ...) becomes the
//    entire line, which encloses everything.
// Relational operators (<, <=, >, >=) exist only so Eigen's algorithms compile; they mean
// "possibly". Verification code uses certainly_* / possibly_* by name.
#pragma once

#include <boost/numeric/interval.hpp>

#include <cmath>
#include <iosfwd>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fbv/core/rounding.hpp"

namespace fbv {

// Stated in every certificate: the default elementary backend rests on it (`fbverify check
// --exact` replays with MPFI's instead, see ElementaryBackend below).
inline constexpr const char* kTranscendentalAssumption =
    "sin, cos, tan, exp and log are glibc's double functions called in round-to-nearest, each "
    "result widened outward by 2 ulps; this assumes glibc's documented accuracy on x86-64 "
    "(at most 1 ulp for sin, cos, exp, log; 2 ulps for tan are covered by the widening of a "
    "monotone piece). Interior extrema of sin/cos and poles of tan are located with an "
    "interval enclosure of pi.";

namespace detail {

// Boost rounding policy: opposite-trick arithmetic in upward mode, verified per operation.
struct CheckedUpwardRounding : boost::numeric::interval_lib::rounded_arith_opp<double> {
  CheckedUpwardRounding() { require_upward_rounding(); }
  // Boost's versions change the rounding mode; fbverify never calls them (see sqrt, midpoint).
  double sqrt_down(const double&) = delete;
  double sqrt_up(const double&) = delete;
  double median(const double&, const double&) = delete;
};

using BoostInterval = boost::numeric::interval<
    double, boost::numeric::interval_lib::policies<
                CheckedUpwardRounding, boost::numeric::interval_lib::checking_base<double>>>;

}  // namespace detail

class Interval {
 public:
  using Base = detail::BoostInterval;

  constexpr Interval() : lo_(0.0), hi_(0.0) {}
  // A double is an exact point. Decimal literals are not: use from_decimal("0.1").
  Interval(double x);  // NOLINT(google-explicit-constructor): Eigen needs Scalar(0), Scalar(1)
  Interval(double lo, double hi);

  // Encloses the real number written in decimal/scientific notation (directed strtod).
  // Throws std::invalid_argument on anything that is not a finite decimal number.
  static Interval from_decimal(std::string_view text);
  static Interval pi();
  static Interval entire() {
    return raw(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  }
  static Interval from_base(const Base& b) { return raw(b.lower(), b.upper()); }

  double lower() const { return lo_; }
  double upper() const { return hi_; }
  Base base() const { return Base(lo_, hi_, true); }

  // A point of the interval (finite whenever possible), computed without changing the mode.
  double midpoint() const;
  // An upper bound of the radius: every point lies within radius() of midpoint().
  double radius() const;
  // An upper bound of hi - lo.
  double width() const;
  double magnitude() const { return std::fmax(std::fabs(lo_), std::fabs(hi_)); }  // max |x|
  double mignitude() const;                                                      // min |x|

  bool contains(double x) const { return lo_ <= x && x <= hi_; }
  bool contains(const Interval& x) const { return lo_ <= x.lo_ && x.hi_ <= hi_; }
  bool is_point() const { return lo_ == hi_; }
  bool is_finite() const { return std::isfinite(lo_) && std::isfinite(hi_); }
  bool contains_zero() const { return lo_ <= 0.0 && 0.0 <= hi_; }

  Interval& operator+=(const Interval& y);
  Interval& operator-=(const Interval& y);
  Interval& operator*=(const Interval& y);
  Interval& operator/=(const Interval& y);

  // Builds from bounds already known to be ordered (no checks); NaN bounds mean "entire".
  static Interval raw(double lo, double hi) {
    Interval r;
    if (lo != lo || hi != hi) [[unlikely]] {
      r.lo_ = -std::numeric_limits<double>::infinity();
      r.hi_ = std::numeric_limits<double>::infinity();
    } else {
      r.lo_ = lo;
      r.hi_ = hi;
    }
    return r;
  }

 private:
  double lo_, hi_;
};

// Arithmetic (upward mode must be in force: construct a RoundingScope).
Interval operator+(const Interval& x, const Interval& y);
Interval operator-(const Interval& x, const Interval& y);
Interval operator*(const Interval& x, const Interval& y);
Interval operator/(const Interval& x, const Interval& y);
inline Interval operator+(const Interval& x) { return x; }
inline Interval operator-(const Interval& x) { return Interval::raw(-x.upper(), -x.lower()); }

inline Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }

Interval sqr(const Interval& x);
Interval pow(const Interval& x, int n);
Interval sqrt(const Interval& x);
Interval abs(const Interval& x);
Interval min(const Interval& x, const Interval& y);
Interval max(const Interval& x, const Interval& y);
Interval sin(const Interval& x);
Interval cos(const Interval& x);
template <class T>
struct SinCosOf {
  T sin, cos;
};
using SinCos = SinCosOf<Interval>;
SinCos sincos(const Interval& x);
Interval tan(const Interval& x);
Interval exp(const Interval& x);
Interval log(const Interval& x);

// The interval elementary functions above call the backend in force, so that `fbverify check
// --exact` can replay a certificate with MPFI's proven functions (src/checker) while the core
// depends on nothing but libm. Each function is called with round-upward in force and returns
// with it in force; it encloses the range over [x] ([-1, 1] bounds sin and cos; tan is the whole
// line wherever [x] may reach a pole; log encloses the range over [x] ∩ (0, inf), and is the whole
// line where that part is empty).
struct ElementaryBackend {
  const char* name;  // what the functions rest on, as printed by `fbverify check`
  bool proven;       // false: they rest on kTranscendentalAssumption
  Interval (*sin)(const Interval&);
  Interval (*cos)(const Interval&);
  SinCos (*sincos)(const Interval&);
  Interval (*tan)(const Interval&);
  Interval (*exp)(const Interval&);
  Interval (*log)(const Interval&);
};
const ElementaryBackend& libm_backend();         // the default: glibc widened by 2 ulps
const ElementaryBackend& elementary_backend();   // the one in force

// Puts `backend` in force for its lifetime, then the previous one again. Worker threads read the
// backend without locking: construct the scope before interval work starts, and not while other
// threads evaluate.
class ElementaryBackendScope {
 public:
  explicit ElementaryBackendScope(const ElementaryBackend& backend);
  ~ElementaryBackendScope();
  ElementaryBackendScope(const ElementaryBackendScope&) = delete;
  ElementaryBackendScope& operator=(const ElementaryBackendScope&) = delete;

 private:
  const ElementaryBackend* previous_;
};

inline Interval hull(const Interval& x, const Interval& y) {
  return Interval::raw(std::fmin(x.lower(), y.lower()), std::fmax(x.upper(), y.upper()));
}
inline std::optional<Interval> intersection(const Interval& x, const Interval& y) {
  const double lo = std::fmax(x.lower(), y.lower()), hi = std::fmin(x.upper(), y.upper());
  if (lo > hi) return std::nullopt;
  return Interval::raw(lo, hi);
}

inline double midpoint(const Interval& x) { return x.midpoint(); }
inline double radius(const Interval& x) { return x.radius(); }
inline double width(const Interval& x) { return x.width(); }

// Certain comparisons: true only if the relation holds for every pair of members.
inline bool certainly_lt(const Interval& x, const Interval& y) { return x.upper() < y.lower(); }
inline bool certainly_le(const Interval& x, const Interval& y) { return x.upper() <= y.lower(); }
inline bool certainly_gt(const Interval& x, const Interval& y) { return x.lower() > y.upper(); }
inline bool certainly_ge(const Interval& x, const Interval& y) { return x.lower() >= y.upper(); }
// Possible comparisons: true if the relation holds for some pair of members.
inline bool possibly_lt(const Interval& x, const Interval& y) { return x.lower() < y.upper(); }
inline bool possibly_le(const Interval& x, const Interval& y) { return x.lower() <= y.upper(); }
inline bool possibly_gt(const Interval& x, const Interval& y) { return x.upper() > y.lower(); }
inline bool possibly_ge(const Interval& x, const Interval& y) { return x.upper() >= y.lower(); }

// For Eigen only ("possibly" semantics; makes LLT fail whenever a pivot may be <= 0).
inline bool operator<(const Interval& x, const Interval& y) { return possibly_lt(x, y); }
inline bool operator<=(const Interval& x, const Interval& y) { return possibly_le(x, y); }
inline bool operator>(const Interval& x, const Interval& y) { return possibly_gt(x, y); }
inline bool operator>=(const Interval& x, const Interval& y) { return possibly_ge(x, y); }
// Identity of bounds (Eigen skips exact zeros with it, which is then exact).
inline bool operator==(const Interval& x, const Interval& y) {
  return x.lower() == y.lower() && x.upper() == y.upper();
}
inline bool operator!=(const Interval& x, const Interval& y) { return !(x == y); }

// Adjacent doubles, independent of the rounding mode.
inline double next_down(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
inline double next_up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

// ---- inline definitions of the hot operations -------------------------------------------

inline Interval::Interval(double x) : lo_(x), hi_(x) {
  if (x != x) throw std::invalid_argument("fbv::Interval: NaN is not a number to enclose");
}

inline Interval::Interval(double lo, double hi) : lo_(lo), hi_(hi) {
  if (!(lo <= hi)) throw std::invalid_argument("fbv::Interval: bounds are NaN or not ordered");
}

inline Interval operator+(const Interval& x, const Interval& y) {
  return Interval::from_base(x.base() + y.base());
}
inline Interval operator-(const Interval& x, const Interval& y) {
  return Interval::from_base(x.base() - y.base());
}
inline Interval operator*(const Interval& x, const Interval& y) {
  return Interval::from_base(x.base() * y.base());
}
inline Interval operator/(const Interval& x, const Interval& y) {
  return Interval::from_base(x.base() / y.base());
}
inline Interval sqr(const Interval& x) { return Interval::from_base(boost::numeric::square(x.base())); }
inline Interval pow(const Interval& x, int n) {
  if (n == 0) return Interval(1.0);  // x^0 = 1, also on [0, 0] (Boost returns the whole line)
  return Interval::from_base(boost::numeric::pow(x.base(), n));
}
inline Interval abs(const Interval& x) { return Interval::from_base(boost::numeric::abs(x.base())); }
inline Interval min(const Interval& x, const Interval& y) {
  return Interval::raw(std::fmin(x.lower(), y.lower()), std::fmin(x.upper(), y.upper()));
}
inline Interval max(const Interval& x, const Interval& y) {
  return Interval::raw(std::fmax(x.lower(), y.lower()), std::fmax(x.upper(), y.upper()));
}

std::ostream& operator<<(std::ostream& os, const Interval& x);
std::string to_string(const Interval& x);

}  // namespace fbv
