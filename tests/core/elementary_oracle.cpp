// Exact oracle for fbv::Interval's transcendental functions: sin, cos, sincos, tan, exp, log
// against MPFI ranges (correctly rounded endpoint values, exact extremum/pole analysis) and
// MPFR values at random points of the operands (correctly rounded). 10^6 random intervals per
// function: arguments up to 1e6 (and a share of any magnitude up to DBL_MAX), within a few ulps
// of multiples of pi/2, intervals around and ending next to extrema of sin/cos and poles of
// tan, widths from 0 to beyond 2 pi; exp around overflow and the subnormal range; log of
// subnormals, DBL_MAX, near 1, and of intervals reaching zero or below.
//
// Tightness: fbverify calls glibc in round-to-nearest and widens by 2 ulps, so bounds must be
// within 4 doubles of the optimal ones, and results of points at most 5 doubles wide (where the
// design claims it: |x| <= 2^21 for sin/cos/tan, away from tan's poles).
//
// The checks test whichever ElementaryBackend is in force: the tests of the default one are in
// elementary_oracle_test.cpp, those of MPFI's in tests/checker/mpfi_elementary_test.cpp.
#include <gtest/gtest.h>

#include "oracle.hpp"

namespace oracle {
namespace {

constexpr mpfr_prec_t kP = kTranscendentalPrec;
constexpr std::int64_t kSlack = 4;        // doubles beyond the optimal bound
constexpr std::int64_t kPointWidth = 5;   // doubles from lo to hi for a point argument
constexpr double kTrigTightUpTo = 0x1p21; // beyond: [-1, 1] by design (lattice test saturates)

// The double nearest k * pi / 2 (MPFR): |k| <= 636619 (|x| <= 1e6), or with `large` up to
// 2^50 (|x| <= 1.8e15, where pi's enclosure must be tight for the extremum/pole tests).
double multiple_of_half_pi(Gen& g, bool large = false) {
  const long k = large ? std::lround(std::ldexp(1.0 + g.unit(), g.integer(20, 49)))
                       : std::min(636619L, std::lround(std::ldexp(1.0 + g.unit(), g.integer(0, 19))) - 1);
  Real t(kP);
  mpfr_const_pi(t, MPFR_RNDN);
  mpfr_mul_si(t, t, g.chance(0.5) ? -k : k, MPFR_RNDN);
  mpfr_div_2ui(t, t, 1, MPFR_RNDN);
  return mpfr_get_d(t, MPFR_RNDN);
}

double trig_endpoint(Gen& g) {
  switch (g.integer(0, 9)) {
    case 0:
    case 1: return g.uniform(-8.0, 8.0);
    case 2:
    case 3: return g.near(multiple_of_half_pi(g), 3);
    case 4: return g.uniform(-1e6, 1e6);
    case 5: return g.binade(-1074, 19);  // subnormal to 1e6
    case 6: {
      static constexpr double v[] = {0.0, 0x1.921fb54442d18p+0, 0x1.921fb54442d18p+1,
                                     0x1.921fb54442d18p+2, 1e6, 710.0, 1e-300, 0x1p-1074};
      return g.random_sign(g.near(v[g.integer(0, std::size(v) - 1)], 1));
    }
    case 7: return g.chance(0.25) ? g.any_finite() : g.binade(20, 60);  // beyond 1e6 (costly)
    case 8: return g.uniform(-100.0, 100.0);
    default: return g.near(multiple_of_half_pi(g) / 2, 2);  // odd multiples of pi/4 and others
  }
}

}  // namespace

Interval trig_operand(Gen& g) {
  const auto ordered = Gen::ordered;
  const auto finite = Gen::clamp_finite;
  const double a = trig_endpoint(g);
  switch (g.integer(0, 9)) {
    case 0:
    case 1:
    case 2: return Interval(a);
    case 3: return ordered(a, Gen::step(a, g.integer(-4, 4)));
    case 4:
    case 5: return ordered(a, finite(a + g.random_sign(std::exp2(g.uniform(-40.0, 3.0)))));
    case 6: {  // around an extremum (sin, cos) or pole (tan)
      const double e = multiple_of_half_pi(g, g.chance(0.2)), r = std::exp2(g.uniform(-50.0, 1.0));
      return Interval(e - r, e + r);
    }
    case 7: {  // ending just before/after an extremum or pole
      const double e = g.near(multiple_of_half_pi(g, g.chance(0.2)), 1),
                   w = std::exp2(g.uniform(-30.0, 2.0));
      return g.chance(0.5) ? Interval(e - w, e) : Interval(e, e + w);
    }
    case 8: {  // about a period, or several
      const double w = g.chance(0.5) ? g.uniform(6.0, 6.6) : g.uniform(0.0, 40.0);
      return ordered(a, finite(a + w));
    }
    default: return ordered(a, trig_endpoint(g));
  }
}

namespace {

double exp_endpoint(Gen& g) {
  switch (g.integer(0, 9)) {
    case 0:
    case 1: return g.uniform(-20.0, 20.0);
    case 2: return g.uniform(-760.0, 720.0);
    case 3: return g.near(709.782712893384, 1 << 20);  // log(DBL_MAX): overflow threshold
    case 4: {  // log(DBL_MIN), log(denorm_min), log(denorm_min / 2): the subnormal range
      static constexpr double v[] = {-708.3964185322641, -744.4400719213812, -745.1332191019411};
      return g.chance(0.25) ? g.uniform(-746.0, -708.0) : g.near(v[g.integer(0, 2)], 1 << 20);
    }
    case 5: return g.binade(-1074, -10);
    case 6: return g.special();
    case 7: return g.any_finite();
    case 8: return g.uniform(-1.0, 1.0);
    default: return static_cast<double>(g.integer(-750, 710));
  }
}

double log_endpoint(Gen& g) {
  switch (g.integer(0, 9)) {
    case 0:
    case 1: return std::fabs(g.any_finite());
    case 2: return g.chance(0.5) ? g.near(1.0, 16) : 1.0 + g.binade(-52, -1);
    case 3: return g.uniform(0.0, 10.0);
    case 4: return std::fabs(g.subnormal());
    case 5: return std::fabs(g.special());
    case 6: return std::fabs(g.binade(-1074, 1023));
    case 7: return g.chance(0.5) ? -std::fabs(g.arith()) : 0.0;
    case 8: return g.unit();
    default: return std::fabs(g.binade(-30, 30));
  }
}

}  // namespace

Interval exp_operand(Gen& g) { return g.shaped(exp_endpoint(g), [&] { return exp_endpoint(g); }, true); }
Interval log_operand(Gen& g) { return g.shaped(log_endpoint(g), [&] { return log_endpoint(g); }, true); }

namespace {

enum class Kind { kTrig, kTan, kExp, kLog };

struct ElementaryOp {
  const char* name;
  Kind kind;
  Interval (*operand)(Gen&);
  Interval (*fbv)(const Interval&);
  int (*mpfi)(mpfi_ptr, mpfi_srcptr);
  int (*mpfr)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
};

// Exact range of op over [x] (log: over [x] ∩ (0, inf)); false if that is empty.
bool range(const ElementaryOp& op, Range& j, Range& a, const Interval& x) {
  if (op.kind == Kind::kLog && x.lower() <= 0.0) {
    if (x.upper() <= 0.0) return false;
    mpfr_set_inf(j.lo(), -1);
    mpfr_set_d(j.hi(), x.upper(), MPFR_RNDN);
    mpfr_log(j.hi(), j.hi(), MPFR_RNDU);
    return true;
  }
  a.set(x);
  op.mpfi(j, a);
  return true;
}

bool is_entire(const Interval& r) { return r.lower() == -kInf && r.upper() == kInf; }

// Tightness claims of the design (see the top of the file).
template <class What>
void tightness(const ElementaryOp& op, const Interval& x, const Interval& r, const Range& j,
               Stats& s, What&& what) {
  if ((op.kind == Kind::kTrig || op.kind == Kind::kTan) && x.magnitude() > kTrigTightUpTo) return;
  if (op.kind == Kind::kTan && is_entire(r)) {
    // Allowed only where [x] may reach a pole: the exact range is entire or huge.
    const bool near_pole = mpfi_inf_p(j) || mpfr_get_exp(j.lo()) > 30 || mpfr_get_exp(j.hi()) > 30;
    if (!near_pole) {
      ++s.loose;
      s.note("NEEDLESSLY ENTIRE " + what() + " exact " + hex(j));
    }
    return;
  }
  s.tight(r, j, kSlack, what);
  if (x.is_point() && r.is_finite()) s.narrow(r, kPointWidth, what);
}

void check_elementary(const ElementaryOp& op, Gen& g, std::size_t n, Stats& s) {
  Range j(kP), k(kP), a(kP);
  Real u(kP), v(kP);
  for (std::size_t i = 0; i < n; ++i) {
    const Interval x = nearest([&] { return op.operand(g); });
    const Interval r = settle(op.fbv(x));
    nearest([&] {
      ++s.cases;
      s.result(r);
      const auto what = [&] { return std::string(op.name) + " x=" + hex(x); };
      if (range(op, j, a, x)) {
        s.enclose(r, j, what);
        tightness(op, x, r, j, s, what);
      }
      // Points: the range check was the point check for a point; otherwise half of the
      // cases also check a random point against MPFR directly (a cross-check of MPFI).
      if (x.is_point() || g.chance(0.5)) return;
      const double p = g.member(x);
      if (op.kind == Kind::kLog && !(p > 0.0)) return;
      mpfr_set_d(u, p, MPFR_RNDN);
      k.set_rounded(v, op.mpfr(v, u, MPFR_RNDN));
      s.enclose(r, k, [&] { return what() + " at " + hex(p); });
    });
  }
}

const ElementaryOp kSin{"sin", Kind::kTrig, trig_operand, [](const Interval& x) { return fbv::sin(x); },
                        mpfi_sin, mpfr_sin};
const ElementaryOp kCos{"cos", Kind::kTrig, trig_operand, [](const Interval& x) { return fbv::cos(x); },
                        mpfi_cos, mpfr_cos};
const ElementaryOp kTan{"tan", Kind::kTan, trig_operand, [](const Interval& x) { return fbv::tan(x); },
                        mpfi_tan, mpfr_tan};
const ElementaryOp kExp{"exp", Kind::kExp, exp_operand, [](const Interval& x) { return fbv::exp(x); },
                        mpfi_exp, mpfr_exp};
const ElementaryOp kLog{"log", Kind::kLog, log_operand, [](const Interval& x) { return fbv::log(x); },
                        mpfi_log, mpfr_log};

// sincos: both components against MPFI, points against mpfr_sin_cos.
void check_sincos(Gen& g, std::size_t n, Stats& s) {
  Range js(kP), jc(kP), k(kP), a(kP);
  Real u(kP), vs(kP), vc(kP);
  for (std::size_t i = 0; i < n; ++i) {
    const Interval x = nearest([&] { return trig_operand(g); });
    const fbv::SinCos sc = fbv::sincos(x);
    const Interval rs = settle(sc.sin), rc = settle(sc.cos);
    nearest([&] {
      ++s.cases;
      s.result(rs);
      s.result(rc);
      const auto what_s = [&] { return "sincos.sin x=" + hex(x); };
      const auto what_c = [&] { return "sincos.cos x=" + hex(x); };
      range(kSin, js, a, x);
      range(kCos, jc, a, x);
      s.enclose(rs, js, what_s);
      s.enclose(rc, jc, what_c);
      tightness(kSin, x, rs, js, s, what_s);
      tightness(kCos, x, rc, jc, s, what_c);
      if (x.is_point() || g.chance(0.5)) return;
      const double p = g.member(x);
      mpfr_set_d(u, p, MPFR_RNDN);
      // Ternary of mpfr_sin_cos: sin's in bits 0-1, cos's in bits 2-3 (1: rounded up, 2: down).
      const int t = mpfr_sin_cos(vs, vc, u, MPFR_RNDN);
      const auto ternary = [](int b) { return b == 1 ? 1 : b == 2 ? -1 : 0; };
      k.set_rounded(vs, ternary(t & 3));
      s.enclose(rs, k, [&] { return what_s() + " at " + hex(p); });
      k.set_rounded(vc, ternary((t >> 2) & 3));
      s.enclose(rc, k, [&] { return what_c() + " at " + hex(p); });
    });
  }
}

template <const ElementaryOp& op>
void run(Gen& g, std::size_t n, Stats& s) {
  check_elementary(op, g, n, s);
}

}  // namespace

std::vector<NamedCheck> elementary_checks() {
  return {{"sin", run<kSin>}, {"cos", run<kCos>}, {"sincos", check_sincos},
          {"tan", run<kTan>}, {"exp", run<kExp>}, {"log", run<kLog>}};
}

void expect_elementary_edge_cases() {
  fbv::RoundingScope scope;
  const Interval pi = Interval::pi();
  EXPECT_TRUE(fbv::sin(pi).contains(0.0));
  EXPECT_EQ(fbv::cos(pi).lower(), -1.0);
  EXPECT_EQ(fbv::sin(Interval(0.0, 2.0)).upper(), 1.0);  // contains pi/2
  EXPECT_LT(fbv::sin(Interval(0.0, 1.5)).upper(), 1.0);  // does not
  EXPECT_EQ(fbv::cos(Interval(-0x1p-1074, 0x1p-1074)).upper(), 1.0);
  EXPECT_EQ(fbv::sin(Interval(1e6, 1e6 + 7.0)), Interval(-1.0, 1.0));  // more than a period
  EXPECT_EQ(fbv::sin(Interval(-kInf, 0.0)), Interval(-1.0, 1.0));
  EXPECT_EQ(fbv::tan(Interval(1.0, 2.0)), Interval::entire());  // pole at pi/2
  EXPECT_TRUE(fbv::tan(Interval(-1.0, 1.0)).is_finite());
  EXPECT_EQ(fbv::exp(Interval(-kInf, 0.0)).lower(), 0.0);
  EXPECT_EQ(fbv::exp(Interval(710.0)).upper(), kInf);  // overflow
  EXPECT_EQ(fbv::exp(Interval(-746.0)).lower(), 0.0);  // underflow below denorm_min / 2
  EXPECT_GT(fbv::exp(Interval(-746.0)).upper(), 0.0);
  EXPECT_EQ(fbv::log(Interval(0.0, 1.0)).lower(), -kInf);
  EXPECT_EQ(fbv::log(Interval(-2.0, -1.0)), Interval::entire());  // defined nowhere
  EXPECT_TRUE(fbv::log(Interval(1.0)).contains(0.0));
  // The backend may switch modes internally; the caller's upward mode is restored.
  EXPECT_TRUE(fbv::upward_rounding_in_force());
}

}  // namespace oracle
