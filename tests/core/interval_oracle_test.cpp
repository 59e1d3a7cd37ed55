// Exact oracle for fbv::Interval's arithmetic: + - * / sqr pow sqrt abs min max against MPFR
// (exact ranges from directed-rounded corner/endpoint values) and MPFI (cross-check on bounded
// operands), plus random points of the operands evaluated by MPFR. 10^6 random cases per
// operation with subnormals, huge magnitudes and overflow, unbounded, zero-straddling, touching
// and negative intervals, and points. Also asserts that + - * / sqr sqrt abs min max are optimal
// (the best double bounds, so results of points are at most 1 ulp wide).
#include <gtest/gtest.h>

#include "oracle.hpp"

namespace oracle {
namespace {

constexpr std::size_t kCases = 1'000'000;

struct Pair {
  Interval x, y;
};

Interval operand(Gen& g) {
  return g.shaped(g.arith(), [&] { return g.arith(); }, /*allow_infinite=*/true);
}

// Second operands correlated with the first: cancellation in + and -, equal signs, near-equal
// bounds, and divisors that touch or straddle zero.
Pair operand_pair(Gen& g) {
  Pair p{operand(g), Interval(0.0)};
  switch (g.integer(0, 9)) {
    case 0: {
      const double c = g.near(g.member(p.x), 2);
      p.y = g.shaped(g.chance(0.5) ? c : -c, [&] { return g.arith(); }, true);
      break;
    }
    case 1: p.y = Interval(g.chance(0.5) ? 0.0 : -0.0); break;
    default: p.y = operand(g);
  }
  return p;
}

bool finite(const Interval& x) { return x.is_finite(); }
bool has_zero(const Interval& x) { return x.lower() <= 0.0 && 0.0 <= x.upper(); }
bool is_point(const Interval& x) { return x.lower() == x.upper(); }

// ---- exact ranges --------------------------------------------------------------------------

using Mpfr2 = int (*)(mpfr_ptr, mpfr_srcptr, double, mpfr_rnd_t);

// RD / RU of a op b into lo / hi-style destinations.
void directed(mpfr_ptr out, Mpfr2 op, double a, double b, mpfr_rnd_t rnd) {
  mpfr_set_d(out, a, MPFR_RNDN);  // exact
  op(out, out, b, rnd);
}

void min_into(mpfr_ptr m, mpfr_srcptr v) {
  if (mpfr_cmp(v, m) < 0) mpfr_set(m, v, MPFR_RNDN);
}
void max_into(mpfr_ptr m, mpfr_srcptr v) {
  if (mpfr_cmp(v, m) > 0) mpfr_set(m, v, MPFR_RNDN);
}

bool add_range(Range& j, const Interval& x, const Interval& y) {
  directed(j.lo(), mpfr_add_d, x.lower(), y.lower(), MPFR_RNDD);
  directed(j.hi(), mpfr_add_d, x.upper(), y.upper(), MPFR_RNDU);
  return true;
}
bool sub_range(Range& j, const Interval& x, const Interval& y) {
  directed(j.lo(), mpfr_sub_d, x.lower(), y.upper(), MPFR_RNDD);
  directed(j.hi(), mpfr_sub_d, x.upper(), y.lower(), MPFR_RNDU);
  return true;
}
// Hull of the corner products; 0 * inf counts as 0 (the value along the zero edge), which
// gives the closure of the range in the extended reals.
bool mul_range(Range& j, const Interval& x, const Interval& y) {
  mpfr_set_inf(j.lo(), 1);
  mpfr_set_inf(j.hi(), -1);
  Real t;
  for (double a : {x.lower(), x.upper()})
    for (double b : {y.lower(), y.upper()}) {
      if (a == 0.0 || b == 0.0) {
        mpfr_set_zero(t, 1);
        min_into(j.lo(), t);
        max_into(j.hi(), t);
        continue;
      }
      directed(t, mpfr_mul_d, a, b, MPFR_RNDD);
      min_into(j.lo(), t);
      directed(t, mpfr_mul_d, a, b, MPFR_RNDU);
      max_into(j.hi(), t);
    }
  return true;
}
// Range of x / y over the y != 0 of [y]: on each sign part of [y] (zero signed toward it) the
// quotient is monotone in each argument, so its closure is the hull of the corner quotients
// (c / +-0 = +-inf); indeterminate corners 0/0, inf/inf are limits covered by the others.
// Empty when [y] = {0}.
bool div_range(Range& j, const Interval& x, const Interval& y) {
  mpfr_set_inf(j.lo(), 1);
  mpfr_set_inf(j.hi(), -1);
  bool any = false;
  Real t;
  const auto part = [&](double p1, double p2) {
    for (double a : {x.lower(), x.upper()})
      for (double b : {p1, p2}) {
        directed(t, mpfr_div_d, a, b, MPFR_RNDD);
        if (mpfr_nan_p(t)) continue;
        any = true;
        min_into(j.lo(), t);
        directed(t, mpfr_div_d, a, b, MPFR_RNDU);
        max_into(j.hi(), t);
      }
  };
  if (y.lower() < 0.0) part(y.lower(), y.upper() < 0.0 ? y.upper() : -0.0);
  if (y.upper() > 0.0) part(y.lower() > 0.0 ? y.lower() : 0.0, y.upper());
  return any;
}
bool min_range(Range& j, const Interval& x, const Interval& y) {
  mpfr_set_d(j.lo(), std::min(x.lower(), y.lower()), MPFR_RNDN);
  mpfr_set_d(j.hi(), std::min(x.upper(), y.upper()), MPFR_RNDN);
  return true;
}
bool max_range(Range& j, const Interval& x, const Interval& y) {
  mpfr_set_d(j.lo(), std::max(x.lower(), y.lower()), MPFR_RNDN);
  mpfr_set_d(j.hi(), std::max(x.upper(), y.upper()), MPFR_RNDN);
  return true;
}

// x^n over [x]: split at zero into sign pieces (zero signed toward the piece); x^n is monotone
// on each, so the range is the hull of the endpoint powers (MPFR: (+-0)^-k = +-inf or +inf).
// Empty only for n < 0 and [x] = {0}.
bool pow_range(Range& j, const Interval& x, int n) {
  mpfr_set_inf(j.lo(), 1);
  mpfr_set_inf(j.hi(), -1);
  Real t, b;
  bool any = false;
  const auto piece = [&](double p1, double p2) {
    if (n < 0 && p1 == 0.0 && p2 == 0.0) return;
    any = true;
    for (double e : {p1, p2}) {
      mpfr_set_d(b, e, MPFR_RNDN);
      mpfr_pow_si(t, b, n, MPFR_RNDD);
      min_into(j.lo(), t);
      mpfr_pow_si(t, b, n, MPFR_RNDU);
      max_into(j.hi(), t);
    }
  };
  if (x.lower() < 0.0) piece(x.lower(), x.upper() < 0.0 ? x.upper() : -0.0);
  // (std::max(-0.0, 0.0) is -0.0: the zeros are chosen explicitly.)
  if (x.upper() > 0.0) piece(x.lower() > 0.0 ? x.lower() : 0.0, x.upper());
  else if (x.lower() >= 0.0) piece(0.0, 0.0);  // [x] = {0}
  return any;
}
bool sqrt_range(Range& j, const Interval& x) {
  if (x.upper() < 0.0) return false;  // defined nowhere on [x]
  const double lo = std::max(x.lower(), 0.0);
  mpfr_set_d(j.lo(), lo, MPFR_RNDN);
  mpfr_sqrt(j.lo(), j.lo(), MPFR_RNDD);
  mpfr_set_d(j.hi(), x.upper(), MPFR_RNDN);
  mpfr_sqrt(j.hi(), j.hi(), MPFR_RNDU);
  return true;
}

// min / max of a double-pair as MPFR-style "a op b" (exact).
int min_d(mpfr_ptr out, mpfr_srcptr a, double b, mpfr_rnd_t) {
  if (mpfr_cmp_d(a, b) > 0) mpfr_set_d(out, b, MPFR_RNDN);
  else mpfr_set(out, a, MPFR_RNDN);
  return 0;
}
int max_d(mpfr_ptr out, mpfr_srcptr a, double b, mpfr_rnd_t) {
  if (mpfr_cmp_d(a, b) < 0) mpfr_set_d(out, b, MPFR_RNDN);
  else mpfr_set(out, a, MPFR_RNDN);
  return 0;
}

// ---- binary operations ---------------------------------------------------------------------

struct BinaryOp {
  const char* name;
  Interval (*fbv)(const Interval&, const Interval&);
  bool (*range)(Range&, const Interval&, const Interval&);  // exact range; false if empty
  Mpfr2 point;                                               // exact value at points (directed)
  int (*mpfi)(mpfi_ptr, mpfi_srcptr, mpfi_srcptr);           // cross-check, bounded operands
  bool is_division;
};

void check_binary(const BinaryOp& op, Gen& g, std::size_t n, Stats& s) {
  Range j, k, a, b;
  for (std::size_t i = 0; i < n; ++i) {
    const Pair p = nearest([&] { return operand_pair(g); });
    const Interval r = settle(op.fbv(p.x, p.y));
    nearest([&] {
      ++s.cases;
      s.result(r);
      const auto what = [&] { return std::string(op.name) + " x=" + hex(p.x) + " y=" + hex(p.y); };
      const bool bounded = finite(p.x) && finite(p.y);
      const bool nonempty = op.range(j, p.x, p.y);
      if (nonempty) {
        s.enclose(r, j, what);
        // Optimal bounds. Division claims it for bounded operands (inf/inf gives "entire")
        // unless both touch zero (Boost's [-a, 0] / [-b, 0] is "entire", exact [0, inf]).
        if (!op.is_division || (bounded && !(has_zero(p.x) && has_zero(p.y)))) s.tight(r, j, 0, what);
        if (is_point(p.x) && is_point(p.y) && r.is_finite()) s.narrow(r, 1, what);
      }
      if (op.mpfi && bounded && !(op.is_division && has_zero(p.y))) {
        a.set(p.x);
        b.set(p.y);
        op.mpfi(k, a, b);
        s.enclose(r, k, [&] { return what() + " (MPFI)"; });
      }
      for (int t = 0; t < 2; ++t) {
        const double u = g.member(p.x), v = g.member(p.y);
        if (op.is_division && v == 0.0) continue;
        directed(k.lo(), op.point, u, v, MPFR_RNDD);
        directed(k.hi(), op.point, u, v, MPFR_RNDU);
        s.enclose(r, k, [&] { return what() + " at " + hex(u) + ", " + hex(v); });
      }
    });
  }
}

const BinaryOp kAdd{"add", [](const Interval& x, const Interval& y) { return x + y; }, add_range,
                    mpfr_add_d, mpfi_add, false};
const BinaryOp kSub{"sub", [](const Interval& x, const Interval& y) { return x - y; }, sub_range,
                    mpfr_sub_d, mpfi_sub, false};
const BinaryOp kMul{"mul", [](const Interval& x, const Interval& y) { return x * y; }, mul_range,
                    mpfr_mul_d, mpfi_mul, false};
const BinaryOp kDiv{"div", [](const Interval& x, const Interval& y) { return x / y; }, div_range,
                    mpfr_div_d, mpfi_div, true};
const BinaryOp kMinOp{"min", [](const Interval& x, const Interval& y) { return fbv::min(x, y); },
                    min_range, min_d, nullptr, false};
const BinaryOp kMaxOp{"max", [](const Interval& x, const Interval& y) { return fbv::max(x, y); },
                    max_range, max_d, nullptr, false};

// ---- unary operations (sqrt, sqr, pow, abs) --------------------------------------------------

struct UnaryCase {
  Interval x;
  int n;  // exponent of pow
};

struct UnaryOp {
  const char* name;
  UnaryCase (*generate)(Gen&);
  Interval (*fbv)(const UnaryCase&);
  bool (*range)(Range&, const UnaryCase&);  // exact range; false if empty
  bool (*point)(Range&, double, int);       // exact value at a point; false if undefined
  int (*mpfi)(mpfi_ptr, mpfi_srcptr);       // cross-check, bounded operands in the domain
  std::int64_t (*slack)(const UnaryCase&, const Range&);  // < 0: no tightness claim
  bool domain_is_nonnegative = false;       // MPFI's sqrt is NaN below zero
};

void check_unary(const UnaryOp& op, Gen& g, std::size_t n, Stats& s) {
  Range j, k, a;
  for (std::size_t i = 0; i < n; ++i) {
    const UnaryCase c = nearest([&] { return op.generate(g); });
    const Interval r = settle(op.fbv(c));
    nearest([&] {
      ++s.cases;
      s.result(r);
      const auto what = [&] {
        return std::string(op.name) + " x=" + hex(c.x) + " n=" + std::to_string(c.n);
      };
      if (op.range(j, c)) {
        s.enclose(r, j, what);
        const std::int64_t slack = op.slack(c, j);
        if (slack >= 0) s.tight(r, j, slack, what);
        if (slack == 0 && is_point(c.x) && r.is_finite()) s.narrow(r, 1, what);
      }
      if (op.mpfi && finite(c.x) && (!op.domain_is_nonnegative || c.x.lower() >= 0.0)) {
        a.set(c.x);
        op.mpfi(k, a);
        s.enclose(r, k, [&] { return what() + " (MPFI)"; });
      }
      for (int t = 0; t < 2; ++t) {
        const double u = g.member(c.x);
        if (!op.point(k, u, c.n)) continue;
        s.enclose(r, k, [&] { return what() + " at " + hex(u); });
      }
    });
  }
}

std::int64_t exact_slack(const UnaryCase&, const Range&) { return 0; }

UnaryCase plain_operand(Gen& g) { return {operand(g), 0}; }

// Exact squares q^2 * 4^k (and neighbours) exercise sqrt's exactness test.
UnaryCase sqrt_operand(Gen& g) {
  if (!g.chance(0.25)) return plain_operand(g);
  const double q = static_cast<double>(g.integer(1, 1 << 26));
  double a = std::ldexp(q * q, 2 * g.integer(-500, 500));
  if (g.chance(0.5)) a = Gen::step(a, g.chance(0.5) ? 1 : -1);
  return {g.shaped(a, [&] { return g.arith(); }, true), 0};
}

UnaryCase pow_operand(Gen& g) {
  static constexpr int kLarge[] = {53, -53, 100, -100, 127, -127, 255, 1000, -1000, 1023};
  UnaryCase c;
  const int kind = g.integer(0, 9);
  c.n = kind < 7 ? g.integer(-4, 6) : kind < 9 ? g.integer(-20, 40) : kLarge[g.integer(0, 9)];
  if (g.chance(0.2)) {  // near 1, where large powers are sensitive
    const double a = g.chance(0.5) ? g.near(1.0, 8) : 1.0 + g.binade(-40, -1);
    c.x = g.shaped(a, [&] { return g.near(1.0, 100); }, false);
  } else {
    c.x = operand(g);
  }
  return c;
}

// Repeated squaring rounds once per multiplication, and squaring doubles the relative error
// carried so far: about |n| roundings (and one more for the reciprocal of a negative power).
// The claim holds where no intermediate is subnormal or overflows.
std::int64_t pow_slack(const UnaryCase& c, const Range& j) {
  if (!finite(c.x) || (c.n == 0 && is_point(c.x) && c.x.lower() == 0.0)) return -1;
  for (mpfr_srcptr e : {j.lo(), j.hi()}) {
    if (mpfr_zero_p(e)) continue;
    if (!mpfr_number_p(e) || mpfr_get_exp(e) < -1000 || mpfr_get_exp(e) > 1000) return -1;
  }
  return c.n == 2 || c.n == 1 || c.n == 0 ? 0 : 2 * std::abs(c.n) + 4;
}

bool sqrt_point(Range& k, double u, int) {
  if (u < 0.0) return false;
  mpfr_set_d(k.lo(), u, MPFR_RNDN);
  mpfr_sqrt(k.lo(), k.lo(), MPFR_RNDD);
  mpfr_set_d(k.hi(), u, MPFR_RNDN);
  mpfr_sqrt(k.hi(), k.hi(), MPFR_RNDU);
  return true;
}
bool pow_point(Range& k, double u, int n) {
  if (u == 0.0 && n < 0) return false;
  Real b;
  mpfr_set_d(b, u, MPFR_RNDN);
  mpfr_pow_si(k.lo(), b, n, MPFR_RNDD);
  mpfr_pow_si(k.hi(), b, n, MPFR_RNDU);
  return true;
}
bool abs_point(Range& k, double u, int) {
  mpfr_set_d(k.lo(), std::fabs(u), MPFR_RNDN);
  mpfr_set_d(k.hi(), std::fabs(u), MPFR_RNDN);
  return true;
}

const UnaryOp kSqrt{"sqrt", sqrt_operand, [](const UnaryCase& c) { return fbv::sqrt(c.x); },
                    [](Range& j, const UnaryCase& c) { return sqrt_range(j, c.x); }, sqrt_point,
                    mpfi_sqrt, exact_slack, true};
const UnaryOp kSqr{"sqr", plain_operand, [](const UnaryCase& c) { return fbv::sqr(c.x); },
                   [](Range& j, const UnaryCase& c) { return pow_range(j, c.x, 2); },
                   [](Range& k, double u, int) { return pow_point(k, u, 2); }, mpfi_sqr,
                   exact_slack};
const UnaryOp kPow{"pow", pow_operand, [](const UnaryCase& c) { return fbv::pow(c.x, c.n); },
                   [](Range& j, const UnaryCase& c) { return pow_range(j, c.x, c.n); }, pow_point,
                   nullptr, pow_slack};
const UnaryOp kAbs{"abs", plain_operand, [](const UnaryCase& c) { return fbv::abs(c.x); },
                   [](Range& j, const UnaryCase& c) {
                     Range a;
                     a.set(c.x);
                     mpfi_abs(j, a);
                     return true;
                   },
                   abs_point, mpfi_abs, exact_slack};

template <const BinaryOp& op>
void run_binary(Gen& g, std::size_t n, Stats& s) {
  check_binary(op, g, n, s);
}
template <const UnaryOp& op>
void run_unary(Gen& g, std::size_t n, Stats& s) {
  check_unary(op, g, n, s);
}

void expect_op(const char* name, CheckFn fn, std::uint64_t seed) {
  expect_clean(name, run_chunks(seed, kCases, fn), kCases);
}

}  // namespace

std::vector<NamedCheck> interval_checks() {
  return {{"add", run_binary<kAdd>}, {"sub", run_binary<kSub>},   {"mul", run_binary<kMul>},
          {"div", run_binary<kDiv>}, {"min", run_binary<kMinOp>},   {"max", run_binary<kMaxOp>},
          {"sqr", run_unary<kSqr>},  {"pow", run_unary<kPow>},    {"sqrt", run_unary<kSqrt>},
          {"abs", run_unary<kAbs>}};
}

TEST(IntervalOracle, Addition) { expect_op("add", run_binary<kAdd>, 0x1001); }
TEST(IntervalOracle, Subtraction) { expect_op("sub", run_binary<kSub>, 0x1002); }
TEST(IntervalOracle, Multiplication) { expect_op("mul", run_binary<kMul>, 0x1003); }
TEST(IntervalOracle, Division) { expect_op("div", run_binary<kDiv>, 0x1004); }
TEST(IntervalOracle, Minimum) { expect_op("min", run_binary<kMinOp>, 0x1005); }
TEST(IntervalOracle, Maximum) { expect_op("max", run_binary<kMaxOp>, 0x1006); }
TEST(IntervalOracle, Square) { expect_op("sqr", run_unary<kSqr>, 0x1007); }
TEST(IntervalOracle, IntegerPower) { expect_op("pow", run_unary<kPow>, 0x1008); }
TEST(IntervalOracle, SquareRoot) { expect_op("sqrt", run_unary<kSqrt>, 0x1009); }
TEST(IntervalOracle, AbsoluteValue) { expect_op("abs", run_unary<kAbs>, 0x100a); }

// Hand-picked edge cases with known answers (the random runs cover them statistically).
TEST(IntervalOracle, EdgeCases) {
  fbv::RoundingScope scope;
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_EQ(third.upper(), Gen::step(third.lower(), 1));
  // Division by intervals touching or containing zero (containment-set semantics).
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(0.0, 4.0), Interval(0.25, kInf));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-4.0, 0.0), Interval(-kInf, -0.25));
  EXPECT_EQ(Interval(1.0, 2.0) / Interval(-1.0, 1.0), Interval(-kInf, kInf));
  EXPECT_EQ(Interval(0.0) / Interval(-1.0, 1.0), Interval(0.0));
  EXPECT_TRUE((Interval(1.0) / Interval(0.0)).contains(Interval::entire()));
  // Overflow goes to infinity on the outer side only.
  const Interval big = Interval(kMax) + Interval(kMax);
  EXPECT_EQ(big.lower(), kMax);
  EXPECT_EQ(big.upper(), kInf);
  // Subnormal products are directed, not flushed.
  const Interval tiny = Interval(kTrueMin) * Interval(0.5);
  EXPECT_EQ(tiny.lower(), 0.0);
  EXPECT_EQ(tiny.upper(), kTrueMin);
  // sqrt: exact squares are points, others are one ulp wide; negative parts are cut off.
  EXPECT_EQ(fbv::sqrt(Interval(0x1p-1074)), Interval(0x1p-537));
  EXPECT_EQ(fbv::sqrt(Interval(-4.0, 9.0)), Interval(0.0, 3.0));
  const Interval r2 = fbv::sqrt(Interval(2.0));
  EXPECT_EQ(r2.upper(), Gen::step(r2.lower(), 1));
  // pow: even powers of zero-straddling intervals start at 0; negative powers have poles.
  EXPECT_EQ(fbv::pow(Interval(-2.0, 3.0), 2), Interval(0.0, 9.0));
  EXPECT_EQ(fbv::pow(Interval(-2.0, 3.0), 3), Interval(-8.0, 27.0));
  EXPECT_EQ(fbv::pow(Interval(0.0, 2.0), -1), Interval(0.5, kInf));
  EXPECT_EQ(fbv::abs(Interval(-3.0, 2.0)), Interval(0.0, 3.0));
  EXPECT_EQ(fbv::min(Interval(-3.0, 2.0), Interval(-1.0, 1.0)), Interval(-3.0, 1.0));
  EXPECT_EQ(fbv::max(Interval(-3.0, 2.0), Interval(-1.0, 1.0)), Interval(-1.0, 2.0));
}

}  // namespace oracle
