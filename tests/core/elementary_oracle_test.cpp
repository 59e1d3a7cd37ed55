// The default ElementaryBackend (glibc, widened) against the exact oracle of
// elementary_oracle.cpp: 10^6 random intervals per function, and the edge cases.
#include <gtest/gtest.h>

#include "oracle.hpp"

namespace oracle {
namespace {

constexpr std::size_t kCases = 1'000'000;

void expect_op(const char* name, std::uint64_t seed) {
  ASSERT_FALSE(fbv::elementary_backend().proven) << "these tests are of the default backend";
  for (const auto& c : elementary_checks())
    if (std::string(c.name) == name) return expect_clean(name, run_chunks(seed, kCases, c.run), kCases);
  FAIL() << "no check " << name;
}

TEST(IntervalOracle, Sin) { expect_op("sin", 0x2001); }
TEST(IntervalOracle, Cos) { expect_op("cos", 0x2002); }
TEST(IntervalOracle, SinCos) { expect_op("sincos", 0x2003); }
TEST(IntervalOracle, Tan) { expect_op("tan", 0x2004); }
TEST(IntervalOracle, Exp) { expect_op("exp", 0x2005); }
TEST(IntervalOracle, Log) { expect_op("log", 0x2006); }

TEST(IntervalOracle, ElementaryEdgeCases) { expect_elementary_edge_cases(); }

}  // namespace
}  // namespace oracle
