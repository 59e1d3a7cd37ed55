// Exact oracle for fbv::Affine. Per operation (+, -, *, unary -, sqr, sin, cos), 10^6 random
// operand pairs: affine forms over 3 symbols with centres, coefficients and error terms of
// mixed scales, and a random point of their domain (symbols e in [-1, 1]^3, shared; each
// operand's own error d in [-err, err]; the vertices and the error's ends are favoured). The
// exact value of the operation at that point, minus the result's linear part at the same e,
// must lie in [-err, err] of the result: the contract of affine.hpp. Arithmetic is decided
// exactly (MPFI at 2600 bits holds these sums and products without rounding); sin and cos at
// 256 bits, re-decided at 1024 bits if not clearly inside.
#include <gtest/gtest.h>

#include <array>

#include "fbv/core/affine.hpp"
#include "oracle.hpp"

namespace oracle {
namespace {

constexpr int kSymbols = 3;
constexpr std::size_t kCases = 1'000'000;
constexpr mpfr_prec_t kExactPrec = 2600, kSlowPrec = 1024;

enum class AOp { kAdd, kSub, kMul, kNeg, kSqr, kSin, kCos };
const char* name(AOp op) {
  static const char* names[] = {"affine +", "affine -", "affine *", "affine neg", "affine sqr", "affine sin", "affine cos"};
  return names[static_cast<int>(op)];
}
bool transcendental(AOp op) { return op == AOp::kSin || op == AOp::kCos; }

struct Operand {
  double centre;
  std::array<double, kSymbols> coefficients;
  double error;
  fbv::Affine form() const { return fbv::Affine::from_terms(centre, coefficients, error); }
};

// Mixed scales; sin and cos arguments moderate (their ranges matter, not their binades).
double magnitude(Gen& g, bool moderate) {
  if (moderate) return g.chance(0.5) ? g.uniform(-4.0, 4.0) : g.binade(-30, 2);
  switch (g.integer(0, 4)) {
    case 0: return g.uniform(-4.0, 4.0);
    case 1: return g.binade(-200, 200);
    case 2: return static_cast<double>(g.integer(-1000, 1000));
    case 3: return g.random_sign(std::ldexp(static_cast<double>(g.integer(1, 15)), g.integer(-60, 60)));
    default: return g.binade(-40, 40);
  }
}

Operand random_operand(Gen& g, bool moderate) {
  Operand x{magnitude(g, moderate), {}, 0.0};
  for (double& a : x.coefficients) a = g.chance(0.2) ? 0.0 : magnitude(g, moderate) * (moderate ? 0.5 : 1.0);
  if (!g.chance(0.3)) x.error = std::fabs(magnitude(g, moderate)) * (moderate ? 0.25 : 1.0);
  return x;
}

double symbol_value(Gen& g) {
  switch (g.integer(0, 3)) {
    case 0: return -1.0;
    case 1: return 1.0;
    default: return g.uniform(-1.0, 1.0);
  }
}
double error_value(Gen& g, double err) {
  switch (g.integer(0, 3)) {
    case 0: return -err;
    case 1: return err;
    default: return g.uniform(-err, err);
  }
}

// out = centre + sum_k coefficients[k] e[k] (+ d), in MPFI (exact at kExactPrec for these operands).
void value_at(mpfi_ptr out, double centre, const std::array<double, kSymbols>& coefficients,
              const std::array<double, kSymbols>& e, double d, mpfr_prec_t p) {
  Range t(p);
  mpfi_set_d(out, centre);
  for (int k = 0; k < kSymbols; ++k) {
    mpfi_set_d(t, coefficients[k]);
    mpfi_mul_d(t, t, e[k]);
    mpfi_add(out, out, t);
  }
  mpfi_add_d(out, out, d);
}

// Whether op(x, y) at the point, minus the result's linear part there, lies in [-err, err].
bool decide(AOp op, const Operand& x, const Operand& y, const std::array<double, kSymbols>& e, double dx,
            double dy, const fbv::Affine& r, mpfr_prec_t p) {
  Range vx(p), vy(p), exact(p), linear(p);
  value_at(vx, x.centre, x.coefficients, e, dx, p);
  value_at(vy, y.centre, y.coefficients, e, dy, p);
  switch (op) {
    case AOp::kAdd: mpfi_add(exact, vx, vy); break;
    case AOp::kSub: mpfi_sub(exact, vx, vy); break;
    case AOp::kMul: mpfi_mul(exact, vx, vy); break;
    case AOp::kNeg: mpfi_neg(exact, vx); break;
    case AOp::kSqr: mpfi_sqr(exact, vx); break;
    case AOp::kSin: mpfi_sin(exact, vx); break;
    case AOp::kCos: mpfi_cos(exact, vx); break;
  }
  std::array<double, kSymbols> rc;
  for (int k = 0; k < kSymbols; ++k) rc[k] = r.coefficient(k);
  value_at(linear, r.centre(), rc, e, 0.0, p);
  mpfi_sub(exact, exact, linear);
  return inside(exact, Interval::raw(-r.error(), r.error()));
}

void check_operation(AOp op, Gen& g, std::size_t n, Stats& s) {
  for (std::size_t i = 0; i < n; ++i) {
    Operand x, y;
    std::array<double, kSymbols> e;
    double dx, dy;
    nearest([&] {
      x = random_operand(g, transcendental(op));
      y = random_operand(g, transcendental(op));
      for (double& ek : e) ek = symbol_value(g);
      dx = error_value(g, x.error);
      dy = error_value(g, y.error);
    });
    const fbv::Affine a = x.form(), b = y.form();
    fbv::Affine r;
    switch (op) {
      case AOp::kAdd: r = a + b; break;
      case AOp::kSub: r = a - b; break;
      case AOp::kMul: r = a * b; break;
      case AOp::kNeg: r = -a; break;
      case AOp::kSqr: r = fbv::sqr(a); break;
      case AOp::kSin: r = fbv::sin(a); break;
      case AOp::kCos: r = fbv::cos(a); break;
    }
    s.result(settle(Interval::raw(r.centre(), r.centre())));
    s.result(settle(Interval::raw(-r.error(), r.error())));
    ++s.cases;
    ++s.checks;
    nearest([&] {
      const mpfr_prec_t p = transcendental(op) ? kPrec : kExactPrec;
      if (decide(op, x, y, e, dx, dy, r, p)) return;
      if (transcendental(op) && decide(op, x, y, e, dx, dy, r, kSlowPrec)) return;
      s.violation(std::string(name(op)) + " x = " + hex(x.centre) + " + " + hex(x.coefficients[0]) + " e0 + " +
                  hex(x.coefficients[1]) + " e1 + " + hex(x.coefficients[2]) + " e2 +- " + hex(x.error) +
                  ", y = " + hex(y.centre) + " ... at e = (" + hex(e[0]) + ", " + hex(e[1]) + ", " + hex(e[2]) +
                  ")\n    result centre " + hex(r.centre()) + " error " + hex(r.error()));
    });
  }
}

template <AOp op>
void check(Gen& g, std::size_t n, Stats& s) {
  check_operation(op, g, n, s);
}

TEST(AffineOracle, EveryOperationEnclosesItsExactValue) {
  const std::array<std::pair<AOp, CheckFn>, 7> ops{{{AOp::kAdd, check<AOp::kAdd>},
                                                    {AOp::kSub, check<AOp::kSub>},
                                                    {AOp::kMul, check<AOp::kMul>},
                                                    {AOp::kNeg, check<AOp::kNeg>},
                                                    {AOp::kSqr, check<AOp::kSqr>},
                                                    {AOp::kSin, check<AOp::kSin>},
                                                    {AOp::kCos, check<AOp::kCos>}}};
  for (const auto& [op, fn] : ops)
    expect_clean(name(op), run_chunks(0x5001 + static_cast<int>(op), kCases, fn, 20000), kCases);
}

// The variables' contract: x_k = c + r e_k with [c - r, c + r] containing the box's side, so
// every point of the box has its e_k in [-1, 1], and other symbols are untouched.
TEST(AffineOracle, VariablesCoverTheirBoxSide) {
  fbv::RoundingScope scope;
  const Interval side(-0.3, 1.7);
  const fbv::Affine x = fbv::Affine::variable(side, 1, 3);
  EXPECT_EQ(x.coefficient(0), 0.0);
  EXPECT_EQ(x.coefficient(2), 0.0);
  EXPECT_EQ(x.error(), 0.0);
  EXPECT_LE(x.centre() - x.coefficient(1), side.lower());
  EXPECT_GE(x.centre() + x.coefficient(1), side.upper());
  EXPECT_TRUE(x.range().contains(side));
}

// What affine forms are for: the correlation interval arithmetic loses. On q in [0.4, 0.6],
// sin(q)^2 + cos(q)^2 is 1 up to the second-order error; Interval gives width about 0.4.
TEST(AffineOracle, KeepsTheCorrelationOfSinAndCos) {
  fbv::RoundingScope scope;
  const Interval q(0.4, 0.6);
  const fbv::Affine x = fbv::Affine::variable(q, 0, 1);
  const auto [s, c] = fbv::sincos(x);
  const fbv::Affine one = fbv::sqr(s) + fbv::sqr(c);
  EXPECT_TRUE(one.range().contains(1.0));
  EXPECT_LT(one.range().width(), 0.05);
  EXPECT_GT((fbv::sqr(fbv::sin(q)) + fbv::sqr(fbv::cos(q))).width(), 0.3);
}

TEST(AffineOracle, RefusesWhatItCannotRepresent) {
  fbv::RoundingScope scope;
  EXPECT_THROW(fbv::Affine(Interval::entire()), std::domain_error);
  EXPECT_THROW(fbv::Affine::variable(Interval(0.0, 1.0), 16, 17), std::invalid_argument);
  const std::array<double, 1> a{1.0};
  EXPECT_THROW(fbv::Affine::from_terms(0.0, a, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace oracle
