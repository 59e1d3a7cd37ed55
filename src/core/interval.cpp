// Out-of-line parts of fbv::Interval: sqrt, the transcendental functions (glibc's, and the
// backend hook that can replace them), decimal input, and the bound helpers. Trusted core: every function here is checked against MPFR/MPFI in
// tests/core/interval_oracle_test.cpp.
#include "fbv/core/interval.hpp"

#include <atomic>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <stdexcept>

namespace fbv {

void throw_rounding_error(std::uint32_t csr) {
  char text[256];
  std::snprintf(text, sizeof text,
                "interval arithmetic needs round-upward without FTZ/DAZ, but MXCSR is 0x%04x: "
                "construct an fbv::RoundingScope in this thread before interval work",
                static_cast<unsigned>(csr));
  throw RoundingError(text);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The two doubles adjacent to pi: 0x1.921fb54442d18p+1 < pi < 0x1.921fb54442d19p+1.
constexpr double kPiLower = 0x1.921fb54442d18p+1;
constexpr double kPiUpper = 0x1.921fb54442d19p+1;
constexpr int kLibmWideningUlps = 2;

double widen_down(double y) {
  for (int i = 0; i < kLibmWideningUlps; ++i) y = next_down(y);
  return y;
}
double widen_up(double y) {
  for (int i = 0; i < kLibmWideningUlps; ++i) y = next_up(y);
  return y;
}

// glibc's functions are accurate only in round-to-nearest (they force it internally for some
// paths and not for others), so they are called in that mode and the caller's mode restored.
template <class F>
double libm_nearest(F f, double x) {
  TemporaryRounding nearest(FE_TONEAREST);
  fp_barrier(x);
  double y = f(x);
  fp_barrier(y);
  return y;
}

void libm_sincos_nearest(double x, double& s, double& c) {
  TemporaryRounding nearest(FE_TONEAREST);
  fp_barrier(x);
  ::sincos(x, &s, &c);
  fp_barrier(s);
  fp_barrier(c);
}

// sqrt rounded upward: the instruction honours the mode; the barriers keep GCC from computing
// it before the mode is set or sharing it with another mode's result.
double sqrt_up(double x) {
  require_upward_rounding();
  fp_barrier(x);
  double r = std::sqrt(x);
  fp_barrier(r);
  return r;
}

// Whether offset + k*period lies in [x] for some integer k (a "possibly": false only when no
// such point can be in [x]).
bool may_contain_lattice_point(const Interval& x, const Interval& offset, const Interval& period) {
  const double t_lo = ((Interval(x.lower()) - offset) / period).lower();
  const double t_hi = ((Interval(x.upper()) - offset) / period).upper();
  return std::floor(t_hi) >= std::ceil(t_lo);
}

// Range of a sinusoid on [x] from its endpoint values and the lattices of its maxima (value 1)
// and minima (value -1).
Interval sinusoid_range(const Interval& x, double at_lower, double at_upper,
                        const Interval& maxima_offset, const Interval& minima_offset) {
  const Interval two_pi = Interval(2.0) * Interval::pi();
  double lo = std::fmin(widen_down(at_lower), widen_down(at_upper));
  double hi = std::fmax(widen_up(at_lower), widen_up(at_upper));
  if (may_contain_lattice_point(x, maxima_offset, two_pi)) hi = 1.0;
  if (may_contain_lattice_point(x, minima_offset, two_pi)) lo = -1.0;
  return Interval::raw(std::fmax(lo, -1.0), std::fmin(hi, 1.0));
}

bool covers_a_period(const Interval& x) {
  return !x.is_finite() || x.width() >= 2.0 * kPiLower;
}

const Interval& half_pi() {
  static const Interval h = Interval::raw(kPiLower / 2, kPiUpper / 2);  // exact halvings
  return h;
}

}  // namespace

Interval Interval::pi() { return raw(kPiLower, kPiUpper); }

double Interval::midpoint() const {
  if (lo_ == -kInf && hi_ == kInf) return 0.0;
  if (lo_ == -kInf) return std::fmin(hi_, -DBL_MAX);
  if (hi_ == kInf) return std::fmax(lo_, DBL_MAX);
  // Halving is exact for normal numbers; the clamp covers subnormal rounding in any mode.
  const double m = lo_ * 0.5 + hi_ * 0.5;
  return std::fmin(std::fmax(m, lo_), hi_);
}

// Whatever the current rounding mode, a computed difference is within one ulp of the true
// one, so its successor is an upper bound.
double Interval::radius() const {
  const double m = midpoint();
  return next_up(std::fmax(m - lo_, hi_ - m));
}

double Interval::width() const {
  if (lo_ == hi_) return 0.0;
  return next_up(hi_ - lo_);
}

double Interval::mignitude() const {
  if (contains_zero()) return 0.0;
  return std::fmin(std::fabs(lo_), std::fabs(hi_));
}

Interval sqrt(const Interval& x) {
  if (x.upper() < 0.0) return Interval::entire();  // defined nowhere on [x]
  const double lo = std::fmax(x.lower(), 0.0);     // sqrt is enclosed on [x] ∩ [0, inf)
  const double hi_root = sqrt_up(x.upper());
  double lo_root = sqrt_up(lo);
  // lo_root is the least double >= sqrt(lo); unless it is exact, its predecessor is below.
  const bool exact = lo_root * lo_root == lo && -((-lo_root) * lo_root) == lo;
  if (!exact) lo_root = next_down(lo_root);
  return Interval::raw(std::fmax(lo_root, 0.0), hi_root);
}

namespace {

// The default backend. Called in round-upward (the dispatchers below check it).
Interval libm_sin(const Interval& x) {
  if (covers_a_period(x)) return Interval(-1.0, 1.0);
  const double sa = libm_nearest([](double v) { return std::sin(v); }, x.lower());
  const double sb = libm_nearest([](double v) { return std::sin(v); }, x.upper());
  return sinusoid_range(x, sa, sb, half_pi(), -half_pi());
}

Interval libm_cos(const Interval& x) {
  if (covers_a_period(x)) return Interval(-1.0, 1.0);
  const double ca = libm_nearest([](double v) { return std::cos(v); }, x.lower());
  const double cb = libm_nearest([](double v) { return std::cos(v); }, x.upper());
  return sinusoid_range(x, ca, cb, Interval(0.0), Interval::pi());
}

SinCos libm_sincos(const Interval& x) {
  if (covers_a_period(x)) return {Interval(-1.0, 1.0), Interval(-1.0, 1.0)};
  double sa, ca, sb, cb;
  libm_sincos_nearest(x.lower(), sa, ca);
  if (x.is_point()) {
    sb = sa;
    cb = ca;
  } else {
    libm_sincos_nearest(x.upper(), sb, cb);
  }
  return {sinusoid_range(x, sa, sb, half_pi(), -half_pi()),
          sinusoid_range(x, ca, cb, Interval(0.0), Interval::pi())};
}

Interval libm_tan(const Interval& x) {
  // tan increases between consecutive poles pi/2 + k*pi.
  if (!x.is_finite() || x.width() >= kPiLower ||
      may_contain_lattice_point(x, half_pi(), Interval::pi()))
    return Interval::entire();
  const double ta = libm_nearest([](double v) { return std::tan(v); }, x.lower());
  const double tb = libm_nearest([](double v) { return std::tan(v); }, x.upper());
  return Interval::raw(widen_down(ta), widen_up(tb));
}

Interval libm_exp(const Interval& x) {
  const double ea = libm_nearest([](double v) { return std::exp(v); }, x.lower());
  const double eb = libm_nearest([](double v) { return std::exp(v); }, x.upper());
  const double hi = std::isinf(eb) ? kInf : widen_up(eb);
  return Interval::raw(std::fmax(widen_down(ea), 0.0), hi);
}

Interval libm_log(const Interval& x) {
  if (x.upper() <= 0.0) return Interval::entire();  // defined nowhere on [x]
  const double lb = libm_nearest([](double v) { return std::log(v); }, x.upper());
  const double hi = std::isinf(lb) ? kInf : widen_up(lb);
  if (x.lower() <= 0.0) return Interval::raw(-kInf, hi);  // enclosed on [x] ∩ (0, inf)
  const double la = libm_nearest([](double v) { return std::log(v); }, x.lower());
  return Interval::raw(widen_down(la), hi);
}

constexpr ElementaryBackend kLibmBackend{
    "glibc, widened by 2 ulps", false, libm_sin, libm_cos, libm_sincos, libm_tan, libm_exp, libm_log};

// Read on every call, possibly from many threads at once; written only by the scope below.
std::atomic<const ElementaryBackend*> backend_in_force{&kLibmBackend};

}  // namespace

const ElementaryBackend& libm_backend() { return kLibmBackend; }
const ElementaryBackend& elementary_backend() {
  return *backend_in_force.load(std::memory_order_acquire);
}

ElementaryBackendScope::ElementaryBackendScope(const ElementaryBackend& backend)
    : previous_(backend_in_force.exchange(&backend, std::memory_order_acq_rel)) {}
ElementaryBackendScope::~ElementaryBackendScope() {
  backend_in_force.store(previous_, std::memory_order_release);
}

Interval sin(const Interval& x) {
  require_upward_rounding();
  return elementary_backend().sin(x);
}
Interval cos(const Interval& x) {
  require_upward_rounding();
  return elementary_backend().cos(x);
}
SinCos sincos(const Interval& x) {
  require_upward_rounding();
  return elementary_backend().sincos(x);
}
Interval tan(const Interval& x) {
  require_upward_rounding();
  return elementary_backend().tan(x);
}
Interval exp(const Interval& x) {
  require_upward_rounding();
  return elementary_backend().exp(x);
}
Interval log(const Interval& x) {
  require_upward_rounding();
  return elementary_backend().log(x);
}

namespace {

// A finite decimal: [+-] digits [. digits] [(e|E) [+-] digits], at least one mantissa digit.
bool is_decimal_number(std::string_view s) {
  std::size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == n;
}

double strtod_in_mode(const std::string& text, int mode) {
  TemporaryRounding directed(mode);  // glibc's strtod rounds in the current mode
  errno = 0;
  return std::strtod(text.c_str(), nullptr);
}

}  // namespace

Interval Interval::from_decimal(std::string_view text) {
  if (!is_decimal_number(text))
    throw std::invalid_argument("'" + std::string(text) + "' is not a decimal number");
  const std::string s(text);
  const double lo = strtod_in_mode(s, FE_DOWNWARD);
  const double hi = strtod_in_mode(s, FE_UPWARD);
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument("'" + s + "' is too large for a double");
  return Interval(lo, hi);
}

std::string to_string(const Interval& x) {
  char text[64];
  std::snprintf(text, sizeof text, "[%.17g, %.17g]", x.lower(), x.upper());
  return text;
}

std::ostream& operator<<(std::ostream& os, const Interval& x) { return os << to_string(x); }

}  // namespace fbv
