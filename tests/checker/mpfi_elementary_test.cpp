// MPFI's elementary functions (`fbverify check --exact`) against the exact oracle of
// tests/core/elementary_oracle.cpp (MPFI ranges at 128 bits and MPFR values at random points),
// on the core's edge cases, and compared with the default backend: at least as tight, up to
// an ulp.
#include <gtest/gtest.h>

#include "core/oracle.hpp"
#include "fbv/checker/mpfi_elementary.hpp"

namespace oracle {
namespace {

constexpr std::size_t kCasesPerFunction = 20'000;  // x 6 functions

TEST(MpfiBackend, EnclosesTheExactRangesAndValues) {
  const fbv::ElementaryBackendScope exact(fbv::mpfi_backend());
  std::uint64_t seed = 0x6001;
  for (const auto& c : elementary_checks()) {
    const Stats s = run_chunks(seed++, kCasesPerFunction, c.run, 2500);
    expect_clean((std::string("mpfi ") + c.name).c_str(), s, kCasesPerFunction);
    EXPECT_LE(s.worst_excess, 1) << c.name << ": MPFI's bounds are the optimal doubles";
  }
}

TEST(MpfiBackend, EdgeCases) {
  const fbv::ElementaryBackendScope exact(fbv::mpfi_backend());
  expect_elementary_edge_cases();
}

struct Function {
  const char* name;
  Interval (*operand)(Gen&);
  Interval (*of)(const fbv::ElementaryBackend&, const Interval&);
};
const Function kFunctions[] = {
    {"sin", trig_operand, [](const fbv::ElementaryBackend& b, const Interval& x) { return b.sin(x); }},
    {"cos", trig_operand, [](const fbv::ElementaryBackend& b, const Interval& x) { return b.cos(x); }},
    {"sincos.sin", trig_operand, [](const fbv::ElementaryBackend& b, const Interval& x) { return b.sincos(x).sin; }},
    {"sincos.cos", trig_operand, [](const fbv::ElementaryBackend& b, const Interval& x) { return b.sincos(x).cos; }},
    {"tan", trig_operand, [](const fbv::ElementaryBackend& b, const Interval& x) { return b.tan(x); }},
    {"exp", exp_operand, [](const fbv::ElementaryBackend& b, const Interval& x) { return b.exp(x); }},
    {"log", log_operand, [](const fbv::ElementaryBackend& b, const Interval& x) { return b.log(x); }},
};

// MPFI's result lies in the default backend's, each bound widened by one double.
void expect_at_least_as_tight(const Function& f, const Interval& x) {
  const Interval exact = settle(f.of(fbv::mpfi_backend(), x));
  const Interval assumed = settle(f.of(fbv::libm_backend(), x));
  EXPECT_TRUE(exact.lower() >= fbv::next_down(assumed.lower()) && exact.upper() <= fbv::next_up(assumed.upper()))
      << f.name << " x=" << hex(x) << "\n  mpfi " << hex(exact) << "\n  libm " << hex(assumed);
}

TEST(MpfiBackend, AtLeastAsTightAsTheDefaultOnRandomOperands) {
  fbv::RoundingScope scope;
  Gen g(0x6101);
  for (const auto& f : kFunctions)
    for (int i = 0; i < 5000; ++i) expect_at_least_as_tight(f, nearest([&] { return f.operand(g); }));
}

TEST(MpfiBackend, AtLeastAsTightAsTheDefaultOnEdgeCases) {
  fbv::RoundingScope scope;
  const double pi_lo = Interval::pi().lower(), pi_hi = Interval::pi().upper();
  const Interval edges[] = {Interval::entire(), Interval(-kInf, 0.0), Interval(0.0, kInf), Interval(-kInf, -1.0),
                            Interval(1.0, kInf), Interval(kInf, kInf), Interval(-kInf, -kInf), Interval(0.0),
                            Interval(-0.0, 0.0), Interval(kTrueMin), Interval(-kMax, kMax), Interval(kMax),
                            Interval(-2.0, -1.0), Interval(-1.0, 0.0), Interval(-1.0, 2.0), Interval(0.0, 1.0),
                            Interval(pi_lo / 2), Interval(pi_hi / 2), Interval(pi_lo / 2, pi_hi / 2),
                            Interval(pi_lo), Interval(pi_lo, pi_hi), Interval(-pi_hi, pi_hi), Interval(0.0, 2 * pi_lo),
                            Interval(1e22), Interval(1e300, 1e300), Interval(709.0, 710.0), Interval(-746.0, -745.0),
                            Interval(1e-320, 1e-310), Interval(1.0)};
  for (const auto& f : kFunctions)
    for (const auto& x : edges) expect_at_least_as_tight(f, x);
  // MPFI's sin and cos stay in [-1, 1] where the default clamps.
  for (const auto& x : edges) {
    EXPECT_TRUE(Interval(-1.0, 1.0).contains(fbv::mpfi_backend().sin(x))) << hex(x);
    EXPECT_TRUE(Interval(-1.0, 1.0).contains(fbv::mpfi_backend().cos(x))) << hex(x);
  }
}

TEST(MpfiBackend, IsInForceOnlyInItsScope) {
  EXPECT_EQ(&fbv::elementary_backend(), &fbv::libm_backend());
  {
    const fbv::ElementaryBackendScope exact(fbv::mpfi_backend());
    EXPECT_EQ(&fbv::elementary_backend(), &fbv::mpfi_backend());
    fbv::RoundingScope scope;
    EXPECT_EQ(fbv::sin(Interval(1.0)), fbv::mpfi_backend().sin(Interval(1.0)));
  }
  EXPECT_EQ(&fbv::elementary_backend(), &fbv::libm_backend());
}

}  // namespace
}  // namespace oracle
