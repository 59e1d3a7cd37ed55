// The constants' table (include/fbv/problems/constant_id.hpp): one name per identifier, read
// back to the same identifier, and written to JSON as that name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "fbv/problems/constant_id.hpp"

namespace fbv {
namespace {

TEST(ConstantId, EveryNameIsDistinctAndReadsBackToItsIdentifier) {
  std::set<std::string> names;
  for (const ConstantInfo& c : constant_table()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_EQ(constant_id_of(c.name), c.id) << c.name;
    EXPECT_STREQ(to_string(c.id), c.name);
    EXPECT_EQ(&info_of(c.id), &c) << c.name;
  }
  EXPECT_EQ(names.size(), 16u);
}

TEST(ConstantId, AnUnknownOrMisspelledNameIsNoConstant) {
  for (const char* name : {"", "k_q", "K_g", "k_g ", "lambda_max_h", "45"}) EXPECT_FALSE(constant_id_of(name)) << name;
}

TEST(ConstantId, TheMinimaOverTheBallOfKxAreInfimaOfTheSuspension) {
  for (const ConstantInfo& c : constant_table())
    if (c.domain == ConstantDomain::kKxBall) {
      EXPECT_EQ(c.sense, Sense::kInfimum) << c.name;
      EXPECT_EQ(c.family, ConstantFamily::kSuspension) << c.name;
    }
  EXPECT_EQ(info_of(ConstantId::kMinLambdaMinKs).domain, ConstantDomain::kKxBall);
  EXPECT_EQ(info_of(ConstantId::kLambdaMinH).sense, Sense::kInfimum);
  EXPECT_EQ(info_of(ConstantId::kKx).family, ConstantFamily::kEquilibrium);
}

TEST(ConstantId, JsonHoldsTheNameNeverTheEnumeratorsNumber) {
  const nlohmann::json j = std::vector<ConstantId>{ConstantId::kKg, ConstantId::kMaxSkewBs};
  EXPECT_EQ(j.dump(), R"(["k_g","max_skew_B_s"])");
}

}  // namespace
}  // namespace fbv
