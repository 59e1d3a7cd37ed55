// Shared helpers of the exact-oracle tests of the trusted core (tests/core/*_oracle_test.cpp,
// threads_rounding_test.cpp): MPFR/MPFI wrappers, the exact containment decision, random
// operand generators, and a TBB runner that gives every task its own RoundingScope.
//
// Method. For each random case the exact set S that fbverify must enclose (the range of the
// operation over the operand intervals, or its value at sampled points) is computed by MPFR/MPFI
// as J = [RD_p(inf S), RU_p(sup S)] (directed rounding at p bits). For any p >= 53 a double d
// satisfies d <= RD_p(v) <=> d <= v and d >= RU_p(v) <=> d >= v, so "J inside fbv's result"
// decides "S inside fbv's result" exactly: no tolerance, no false alarm, no miss. Where an
// oracle is only an enclosure (MPFI's own case analysis) the decision is conservative (it can
// only raise false alarms, never hide a violation).
#pragma once

#include <gtest/gtest.h>
#include <mpfi.h>
#include <mpfr.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fbv/core/interval.hpp"

namespace oracle {

using fbv::Interval;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kMax = std::numeric_limits<double>::max();
inline constexpr double kMinNormal = std::numeric_limits<double>::min();
inline constexpr double kTrueMin = std::numeric_limits<double>::denorm_min();

// Reference precision for arithmetic and decimal input (cheap) and for the transcendental
// functions (MPFR sin at 256 bits costs ~3.7 us, at 128 bits ~2.7 us). Both are far above the
// 53 bits the exact decision needs; the margin keeps MPFI's extremum/pole case analysis sharp.
inline constexpr mpfr_prec_t kPrec = 256;
inline constexpr mpfr_prec_t kTranscendentalPrec = 128;

// ---- MPFR / MPFI values -------------------------------------------------------------------

class Real {
 public:
  explicit Real(mpfr_prec_t p = kPrec) { mpfr_init2(v_, p); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  ~Real() { mpfr_clear(v_); }
  operator mpfr_ptr() { return v_; }
  operator mpfr_srcptr() const { return v_; }

 private:
  mpfr_t v_;
};

// A closed set of reals as an MPFI interval with directed-rounded endpoints.
class Range {
 public:
  explicit Range(mpfr_prec_t p = kPrec) { mpfi_init2(v_, p); }
  Range(const Range&) = delete;
  Range& operator=(const Range&) = delete;
  ~Range() { mpfi_clear(v_); }
  operator mpfi_ptr() { return v_; }
  operator mpfi_srcptr() const { return v_; }
  mpfr_ptr lo() { return &v_->left; }
  mpfr_ptr hi() { return &v_->right; }
  mpfr_srcptr lo() const { return &v_->left; }
  mpfr_srcptr hi() const { return &v_->right; }
  void set(const Interval& x) { mpfi_interv_d(v_, x.lower(), x.upper()); }
  // The single real r, known as a round-to-nearest result with MPFR ternary value t.
  void set_rounded(mpfr_srcptr r, int t) {
    mpfr_set(lo(), r, MPFR_RNDD);
    mpfr_set(hi(), r, MPFR_RNDU);
    if (t > 0) mpfr_nextbelow(lo());  // r > exact: RD(exact) is r's predecessor
    if (t < 0) mpfr_nextabove(hi());
  }

 private:
  mpfi_t v_;
};

// Whether the exact set j lies in x (exact decision, see the top of the file).
inline bool inside(mpfi_srcptr j, const Interval& x) {
  return !mpfi_nan_p(j) && mpfr_cmp_d(&j->left, x.lower()) >= 0 &&
         mpfr_cmp_d(&j->right, x.upper()) <= 0;
}

// ---- doubles -------------------------------------------------------------------------------

// Position of x in the ordered list of doubles (+0 and -0 share 0; infinities are adjacent to
// the largest finite doubles): differences count doubles, "ulps", across binades and zero.
inline std::int64_t ordinal(double x) {
  std::int64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b < 0 ? -(b & std::numeric_limits<std::int64_t>::max()) : b;
}
inline double from_ordinal(std::int64_t k) {
  const std::int64_t b = k < 0 ? (-k | std::numeric_limits<std::int64_t>::min()) : k;
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

inline std::string hex(double x) {
  char t[40];
  std::snprintf(t, sizeof t, "%a", x);
  return t;
}
inline std::string hex(const Interval& x) {
  char t[80];
  std::snprintf(t, sizeof t, "[%a, %a]", x.lower(), x.upper());
  return t;
}
inline std::string hex(mpfi_srcptr j) {
  char* t = nullptr;
  mpfr_asprintf(&t, "[%.20Ra, %.20Ra]", &j->left, &j->right);
  std::string s(t);
  mpfr_free_str(t);
  return s;
}

// Runs f in round-to-nearest (oracle and generator code), restoring the caller's mode.
template <class F>
auto nearest(F&& f) {
  fbv::TemporaryRounding mode(FE_TONEAREST);
  return f();
}

// Pins a result computed by fbverify before the next rounding-mode switch (GCC bug 34678: an
// operation may otherwise be moved across fesetround into the oracle's round-to-nearest).
inline Interval settle(const Interval& x) {
  double lo = x.lower(), hi = x.upper();
  fbv::fp_barrier(lo);
  fbv::fp_barrier(hi);
  return Interval::raw(lo, hi);
}

// ---- statistics of one operation -----------------------------------------------------------

struct Stats {
  std::uint64_t cases = 0;       // random operand sets
  std::uint64_t checks = 0;      // enclosure decisions (ranges and sampled points)
  std::uint64_t violations = 0;  // an exact set not enclosed: unsound
  std::uint64_t loose = 0;       // tightness failures
  std::int64_t worst_excess = 0; // largest distance (doubles) of a bound from the optimal one
  std::uint64_t digest = 0;      // of every fbverify result, in order: thread-independent
  std::vector<std::string> notes;  // the first violations, then the first other failures

  void note(const std::string& s) {
    const bool is_violation = s.rfind("VIOLATION", 0) == 0;
    if (notes.size() < 6 || (is_violation && notes.size() < 12)) notes.push_back(s);
  }
  void violation(const std::string& what) {
    ++violations;
    note("VIOLATION " + what);
  }
  void result(const Interval& r) {
    const auto mix = [this](double d) {
      std::uint64_t b;
      std::memcpy(&b, &d, sizeof b);
      digest = (digest ^ b) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
    };
    mix(r.lower());
    mix(r.upper());
  }
  // One enclosure decision: the exact set j must lie in r. `what` describes the case.
  template <class What>
  bool enclose(const Interval& r, mpfi_srcptr j, What&& what) {
    ++checks;
    if (inside(j, r)) return true;
    violation(what() + "\n    fbverify " + hex(r) + "\n    exact    " + hex(j));
    return false;
  }
  // Tightness: each bound of r at most `slack` doubles beyond the optimal double bound of j.
  template <class What>
  void tight(const Interval& r, mpfi_srcptr j, std::int64_t slack, What&& what) {
    const double best_lo = mpfr_get_d(&j->left, MPFR_RNDD);
    const double best_hi = mpfr_get_d(&j->right, MPFR_RNDU);
    const std::int64_t excess =
        std::max(ordinal(best_lo) - ordinal(r.lower()), ordinal(r.upper()) - ordinal(best_hi));
    worst_excess = std::max(worst_excess, excess);
    if (excess > slack) {
      ++loose;
      note("LOOSE by " + std::to_string(excess) + " ulps " + what() + "\n    fbverify " + hex(r) +
           "\n    exact    " + hex(j));
    }
  }
  // Width sanity for results of point operands: at most `doubles` steps from lo to hi.
  template <class What>
  void narrow(const Interval& r, std::int64_t doubles, What&& what) {
    if (ordinal(r.upper()) - ordinal(r.lower()) > doubles) {
      ++loose;
      note("WIDE point result " + what() + ": " + hex(r));
    }
  }
  void merge(const Stats& o) {
    cases += o.cases;
    checks += o.checks;
    violations += o.violations;
    loose += o.loose;
    worst_excess = std::max(worst_excess, o.worst_excess);
    digest = (digest ^ o.digest) * 0x100000001b3ull + 0x2545f4914f6cdd1dull;
    for (const auto& n : o.notes) note(n);
    std::stable_partition(notes.begin(), notes.end(),
                          [](const std::string& n) { return n.rfind("VIOLATION", 0) == 0; });
  }
};

// Prints the summary line and asserts: zero violations, zero tightness failures, enough cases.
inline void expect_clean(const char* op, const Stats& s, std::uint64_t min_cases) {
  std::printf("[oracle] %-22s cases %9llu  checks %9llu  violations %llu  loose %llu  "
              "worst excess %lld ulps\n",
              op, static_cast<unsigned long long>(s.cases),
              static_cast<unsigned long long>(s.checks),
              static_cast<unsigned long long>(s.violations),
              static_cast<unsigned long long>(s.loose), static_cast<long long>(s.worst_excess));
  std::string text;
  for (const auto& n : s.notes) text += "  " + n + "\n";
  EXPECT_GE(s.cases, min_cases) << op;
  EXPECT_EQ(s.violations, 0u) << op << " enclosure violations, first ones:\n" << text;
  EXPECT_EQ(s.loose, 0u) << op << " tightness failures, first ones:\n" << text;
}

// ---- random operands -----------------------------------------------------------------------

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}

  std::uint64_t bits() { return rng_(); }
  double unit() { return static_cast<double>(rng_() >> 11) * 0x1p-53; }  // [0, 1)
  bool chance(double p) { return unit() < p; }
  int integer(int lo, int hi) {
    return lo + static_cast<int>(rng_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  double uniform(double a, double b) { return std::clamp(a + (b - a) * unit(), a, b); }
  double random_sign(double x) { return chance(0.5) ? -x : x; }
  // sign * (1 + f) * 2^e, e uniform in [e_lo, e_hi] (subnormal when e < -1022).
  double binade(int e_lo, int e_hi) {
    return random_sign(std::ldexp(1.0 + unit(), integer(e_lo, e_hi)));
  }
  // Uniform over bit patterns: every binade, subnormals and both zeros equally likely.
  double any_finite() {
    for (;;) {
      std::uint64_t b = rng_();
      double x;
      std::memcpy(&x, &b, sizeof x);
      if (std::isfinite(x)) return x;
    }
  }
  double subnormal() {
    const std::uint64_t b = rng_() & 0x800fffffffffffffull;
    double x;
    std::memcpy(&x, &b, sizeof x);
    return x;
  }
  // x moved by k doubles, staying finite.
  static double step(double x, int k) {
    const double y = from_ordinal(ordinal(x) + k);
    return std::isfinite(y) ? y : std::copysign(kMax, y);
  }
  double near(double x, int max_steps) { return step(x, integer(-max_steps, max_steps)); }
  static double clamp_finite(double x) { return std::isfinite(x) ? x : std::copysign(kMax, x); }
  static Interval ordered(double p, double q) { return p <= q ? Interval(p, q) : Interval(q, p); }

  double special() {
    static constexpr double v[] = {0.0,
                                   -0.0,
                                   1.0,
                                   -1.0,
                                   0.5,
                                   2.0,
                                   3.0,
                                   10.0,
                                   0.1,
                                   kTrueMin,
                                   2 * kTrueMin,
                                   kMinNormal,
                                   kMinNormal - kTrueMin,
                                   0x1p-537,
                                   0x1p-511,
                                   0x1p511,
                                   0x1p512,
                                   0x1p1023,
                                   kMax,
                                   0x1.fffffffffffffp-1,
                                   0x1.0000000000001p0,
                                   0x1p52,
                                   0x1p53,
                                   1e308,
                                   1e-308,
                                   1e-320};
    const double x = random_sign(v[integer(0, std::size(v) - 1)]);
    return chance(0.25) ? near(x, 1) : x;
  }

  // Endpoint mixture for arithmetic: ordinary, all binades, huge (overflow), subnormal,
  // special, integers, short dyadic mantissas (exact results).
  double arith() {
    switch (integer(0, 9)) {
      case 0:
      case 1: return uniform(-4.0, 4.0);
      case 2: return any_finite();
      case 3: return random_sign(uniform(0.25, 1.0) * kMax);
      case 4: return chance(0.5) ? subnormal() : binade(-1030, -1015);
      case 5: return special();
      case 6: return binade(-60, 60);
      case 7: return static_cast<double>(integer(-1000, 1000));
      case 8: return random_sign(std::ldexp(static_cast<double>(integer(1, 15)), integer(-1074, 1020)));
      default: return binade(900, 1023);
    }
  }

  // A double of [x] (finite), biased to the endpoints and their neighbours.
  double member(const Interval& x) {
    const double lo = std::max(x.lower(), -kMax), hi = std::min(x.upper(), kMax);
    if (!(lo < hi)) return lo;
    switch (integer(0, 5)) {
      case 0: return lo;
      case 1: return hi;
      case 2: return from_ordinal(std::min(ordinal(lo) + integer(1, 3), ordinal(hi)));
      case 3: return from_ordinal(std::max(ordinal(hi) - integer(1, 3), ordinal(lo)));
      case 4:  // uniform over the doubles of [x]
        return from_ordinal(
            std::uniform_int_distribution<std::int64_t>(ordinal(lo), ordinal(hi))(rng_));
      default: {  // uniform over the reals of [x]
        const double u = unit(), p = lo * (1 - u) + hi * u;
        return std::isfinite(p) ? std::clamp(p, lo, hi) : hi;
      }
    }
  }
  // A double of the interior of [x] (requires lo < hi, finite bounds or not).
  double interior(const Interval& x) {
    const double lo = std::max(x.lower(), -kMax), hi = std::min(x.upper(), kMax);
    for (int i = 0; i < 8; ++i) {
      const double p = member(x);
      if (lo < p && p < hi) return p;
    }
    return from_ordinal((ordinal(lo) / 2 + ordinal(hi) / 2));
  }

  // An interval of a random shape around the endpoint a; `endpoint` draws further endpoints.
  template <class Endpoint>
  Interval shaped(double a, Endpoint&& endpoint, bool allow_infinite) {
    const auto finite = clamp_finite;
    switch (integer(0, 11)) {
      case 0:
      case 1:
      case 2: return Interval(a);  // point
      case 3: return ordered(a, step(a, integer(1, 4) * (chance(0.5) ? 1 : -1)));
      case 4: {  // relative width 2^-k
        double w = std::fabs(a) * std::ldexp(1.0, -integer(1, 60));
        if (!(w > 0)) w = kTrueMin * integer(1, 8);
        return ordered(finite(a - w), finite(a + w));
      }
      case 5: return Interval(-std::fabs(a), std::fabs(endpoint()));  // straddles zero
      case 6: return ordered(-std::fabs(a), -std::fabs(endpoint()));  // negative
      case 7:
      case 8: return ordered(a, endpoint());  // independent endpoints
      case 9:  // touches zero (either zero)
        if (chance(0.5)) return Interval(chance(0.5) ? 0.0 : -0.0, std::fabs(a));
        return Interval(-std::fabs(a), chance(0.5) ? 0.0 : -0.0);
      case 10:
        if (allow_infinite) {
          switch (integer(0, 2)) {
            case 0: return Interval(-kInf, a);
            case 1: return Interval(a, kInf);
            default: return Interval(-kInf, kInf);
          }
        }
        return ordered(a, step(a, 1));
      default: return ordered(a, finite(a + uniform(-2.0, 2.0)));
    }
  }

 private:
  std::mt19937_64 rng_;
};

inline std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t i) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (i + 1);  // splitmix64
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// ---- running checks ------------------------------------------------------------------------

// A check runs n random cases with generator g and adds them to s. It calls fbverify directly:
// the caller must have upward rounding in force (a RoundingScope on this thread).
using CheckFn = void (*)(Gen& g, std::size_t n, Stats& s);

struct NamedCheck {
  const char* name;
  CheckFn run;
};

// Runs `total` cases of `check` as chunks on TBB tasks; every task constructs its own
// RoundingScope (the floating-point environment is per thread) and seeds its own generator
// from (seed, chunk), and chunks are merged in order: the outcome, digest included, does not
// depend on which thread ran what.
template <class Check>
Stats run_chunks(std::uint64_t seed, std::size_t total, Check check, std::size_t chunk = 25000) {
  const std::size_t chunks = (total + chunk - 1) / chunk;
  std::vector<Stats> part(chunks);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t i) {
    fbv::RoundingScope scope;
    Gen g(mix_seed(seed, i));
    check(g, std::min(chunk, total - i * chunk), part[i]);
  });
  Stats s;
  for (const auto& p : part) s.merge(p);
  return s;
}

// The registries of checks, for the thread tests (defined next to the tests they serve).
std::vector<NamedCheck> interval_checks();    // interval_oracle_test.cpp
std::vector<NamedCheck> elementary_checks();  // elementary_oracle.cpp, of the backend in force
std::vector<NamedCheck> decimal_checks();     // decimal_oracle_test.cpp
std::vector<NamedCheck> dual_checks();        // dual_oracle_test.cpp

// The operands of elementary_checks() (elementary_oracle.cpp), and its edge-case expectations.
Interval trig_operand(Gen& g);
Interval exp_operand(Gen& g);
Interval log_operand(Gen& g);
void expect_elementary_edge_cases();

}  // namespace oracle
