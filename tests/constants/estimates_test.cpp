// Estimates against enclosures (fbverify constants --compare): each verdict follows from the
// enclosure and the estimate's exact decimal, never from a double that rounds it.
#include <gtest/gtest.h>

#include <fstream>
#include <tuple>

#include "fbv/constants/estimates.hpp"
#include "model/test_models.hpp"

namespace fbv {
namespace {

const Enclosure kSupremum{2.0, 3.0, Sense::kSupremum, true};
const Enclosure kInfimum{2.0, 3.0, Sense::kInfimum, true};

EstimateVerdict of(const char* decimal, const Enclosure& e) { return classify_estimate(Interval::from_decimal(decimal), e); }

TEST(ClassifyEstimate, OfASupremumFromTheAttainedValueToTheProvenBound) {
  EXPECT_EQ(of("1.9", kSupremum), EstimateVerdict::kUnderEstimate);
  EXPECT_EQ(of("2.000001", kSupremum), EstimateVerdict::kMatchesAttained);
  EXPECT_EQ(of("2.5", kSupremum), EstimateVerdict::kInsideEnclosure);
  EXPECT_EQ(of("3", kSupremum), EstimateVerdict::kValidBound);
  EXPECT_EQ(of("40", kSupremum), EstimateVerdict::kValidBound);
}

TEST(ClassifyEstimate, OfAnInfimumMirrorsIt) {
  EXPECT_EQ(of("3.1", kInfimum), EstimateVerdict::kOverEstimate);
  EXPECT_EQ(of("2.999999", kInfimum), EstimateVerdict::kMatchesAttained);
  EXPECT_EQ(of("2.5", kInfimum), EstimateVerdict::kInsideEnclosure);
  EXPECT_EQ(of("2", kInfimum), EstimateVerdict::kValidBound);
  EXPECT_EQ(of("-1", kInfimum), EstimateVerdict::kValidBound);
}

// The double nearest 0.1 lies above the decimal 0.1: comparing the double would call the
// decimal a bound of a supremum whose proven end is that double.
TEST(ClassifyEstimate, ComparesTheExactDecimalNotItsNearestDouble) {
  const Enclosure upper_is_0_1{0.05, 0.1, Sense::kSupremum, true};
  EXPECT_EQ(of("0.1", upper_is_0_1), EstimateVerdict::kInsideEnclosure);
  EXPECT_EQ(of("0.10000000000000001", upper_is_0_1), EstimateVerdict::kValidBound);
}

TEST(ClassifyEstimate, WithoutAProvenEndOnlyTheAttainedSideDecides) {
  const Enclosure not_proven{2.0, 3.0, Sense::kSupremum, false};
  EXPECT_EQ(of("1", not_proven), EstimateVerdict::kUnderEstimate);
  EXPECT_EQ(of("40", not_proven), EstimateVerdict::kNoProvenBound);
}

TEST(ClassifyEstimate, AnExactQuantityMatchesOrDiffers) {
  const Enclosure mass{26.371807929746517, 26.37180792974652, std::nullopt, true};
  EXPECT_EQ(of("26.371807929746517", mass), EstimateVerdict::kMatchesValue);
  EXPECT_EQ(of("26.3718", mass), EstimateVerdict::kDiffersFromValue);
}

std::filesystem::path write(const test::ScratchDir& dir, const std::string& text) {
  const auto path = dir.path() / "estimates.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(ReadEstimates, ReadsNamesOfConstantsKAndTheTotalMass) {
  const test::ScratchDir dir;
  const auto e = read_estimates(write(dir, "k_g: 151.074\nk: \"19.99\"\ntotal_mass: 26.4\n"));
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(std::get<ConstantId>(e[0].quantity), ConstantId::kKg);
  EXPECT_EQ(std::get<DerivedQuantity>(e[1].quantity), DerivedQuantity::kK);
  EXPECT_EQ(e[1].text, "19.99");
  EXPECT_TRUE(e[2].value.contains(26.4));
  EXPECT_EQ(constants_needed(e), (std::vector{ConstantId::kKg, ConstantId::kKK, ConstantId::kKx}));
}

void expect_error(const std::string& text, const std::string& says) {
  const test::ScratchDir dir;
  const auto file = write(dir, text);
  try {
    read_estimates(file);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(ReadEstimates, NamesTheLineOfAWrongEntry) {
  expect_error("k_g: 1\nk_q: 2\n", "'k_q' is not a constant fbverify computes");
  expect_error("k_g: 1\nk_g: 2\n", "estimated twice");
  expect_error("k_g: 1\nk_C: nan\n", "not a finite number");
}

TEST(CompareEstimates, RefusesAConstantTheReportLacks) {
  const test::ScratchDir dir;
  const auto estimates = read_estimates(write(dir, "k_C: 1\n"));
  const RobotModel robot;
  EXPECT_THROW(compare_estimates(estimates, ConstantsReport{}, robot), InputError);
}

// k = 13.1 + 0.1 [0.7, 0.9] = [13.17, 13.19], from the attained values to the proven bounds.
TEST(CompareEstimates, ComparesKWithItsDerivedEnclosure) {
  const test::ScratchDir dir;
  const auto estimates = read_estimates(write(dir, "k: 13.15\n"));
  ConstantsReport report;
  for (const auto& [id, lower, upper] : {std::tuple{ConstantId::kKg, 13.1, 13.1}, std::tuple{ConstantId::kKK, 0.1, 0.1},
                                         std::tuple{ConstantId::kKx, 0.7, 0.9}}) {
    CertifiedConstant c;
    c.id = id, c.lower = lower, c.upper = upper;
    report.constants.push_back(c);
  }
  const auto c = compare_estimates(estimates, report, RobotModel{});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].verdict, EstimateVerdict::kUnderEstimate);
  EXPECT_LE(c[0].enclosure.lower, 13.17);
  EXPECT_GE(c[0].enclosure.upper, 13.19);
}

}  // namespace
}  // namespace fbv
