// constants_to_json's derived k (42): outward-rounded from the reported enclosures, present only
// when k_g, k_K and k_x all are, and not proven when one of them is not.
#include <gtest/gtest.h>

#include <cmath>

#include "fbv/problems/constants_json.hpp"

namespace fbv {
namespace {

CertifiedConstant constant(ConstantId id, double lower, double upper, bool valid = true) {
  CertifiedConstant c;
  c.id = id;
  c.lower = lower;
  c.upper = upper;
  c.valid = valid;
  return c;
}

// Chosen so that round-to-nearest lands on the wrong side of both ends: 13.1 + 0.1 * 0.7 rounds
// above the exact sum of these doubles, 13.1 + 0.1 * 0.9 below it (checked with exact fractions).
ConstantsReport report(bool k_x_valid = true) {
  ConstantsReport r;
  r.constants = {constant(ConstantId::kKg, 13.1, 13.1), constant(ConstantId::kKK, 0.1, 0.1), constant(ConstantId::kKx, 0.7, 0.9, k_x_valid)};
  return r;
}

TEST(DerivedK, EnclosesTheSumFromAttainedValuesToProvenBoundsRoundedOutward) {
  const nlohmann::json k = constants_to_json(report())["derived"]["k"];
  const double lower = k["lower"], upper = k["upper"];
  const double nearest_lower = 13.1 + 0.1 * 0.7, nearest_upper = 13.1 + 0.1 * 0.9;
  EXPECT_EQ(lower, std::nextafter(nearest_lower, 0.0));
  EXPECT_EQ(upper, std::nextafter(nearest_upper, 100.0));
  EXPECT_EQ(k["status"], "derived");
  EXPECT_EQ(k["sense"], "supremum");
}

TEST(DerivedK, IsNotProvenWhenKxIsNot) {
  EXPECT_EQ(constants_to_json(report(false))["derived"]["k"]["status"], "not_proven");
}

TEST(DerivedK, IsAbsentWithoutAllThreeConstants) {
  ConstantsReport r = report();
  r.constants.pop_back();
  EXPECT_FALSE(constants_to_json(r).contains("derived"));
}

}  // namespace
}  // namespace fbv
