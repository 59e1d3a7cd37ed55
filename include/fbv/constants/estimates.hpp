// Estimates of the constants (a sampled maximum, a local search's optimum, a published value)
// classified against fbverify's enclosures: `fbverify constants --compare FILE`. An estimate is
// read as a decimal and enclosed exactly; its verdict says only what the enclosure proves. For a
// supremum the lower end is attained, so an estimate below it is not a bound, and the upper end
// is proven, so an estimate at or above it is a valid (conservative) bound. In between, the
// budget did not decide. Infima mirror this. The model's total mass is exact: it matches or not.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fbv/io/input_error.hpp"
#include "fbv/model/robot_model.hpp"
#include "fbv/problems/certified_constant.hpp"

namespace fbv {

enum class EstimateVerdict {
  kMatchesAttained,   // within a relative 1e-6 of the attained end (a value printed to 6 digits)
  kUnderEstimate,     // below a supremum's attained value: not a bound
  kOverEstimate,      // above an infimum's attained value: not a bound
  kValidBound,        // at or beyond the proven end: a conservative bound
  kInsideEnclosure,   // between the two ends: undecided at this budget
  kNoProvenBound,     // the enclosure has no proven end on this domain
  kMatchesValue,      // an exact quantity, within a relative 1e-9
  kDiffersFromValue,
};
const char* to_string(EstimateVerdict v);  // its JSON name, e.g. "under_estimate"
const char* describe(EstimateVerdict v);   // in words, for the text output

// What an estimate is compared with.
struct Enclosure {
  double lower = 0, upper = 0;
  std::optional<Sense> sense;  // nullopt: an exact quantity, enclosed by [lower, upper]
  bool proven = true;          // false: the proven end could not be established
};

EstimateVerdict classify_estimate(const Interval& estimate, const Enclosure& e);

enum class DerivedQuantity { kK, kTotalMass };  // k (42) = k_g + k_K k_x; the model's total mass

struct Estimate {
  std::string name, text;  // the quantity and the number, as written
  std::variant<ConstantId, DerivedQuantity> quantity;
  Interval value;
  SourceLocation where;
};

// FILE is a YAML (or JSON) map from names (a constant, `k` or `total_mass`) to numbers. Throws
// InputError naming the file and line for a name that is no such quantity or a value that is
// not a number.
std::vector<Estimate> read_estimates(const std::filesystem::path& file);
// The constants compute_constants must report for these estimates to be compared.
std::vector<ConstantId> constants_needed(const std::vector<Estimate>& estimates);

struct EstimateComparison {
  Estimate estimate;
  Enclosure enclosure;
  EstimateVerdict verdict;
};
// Throws InputError (at the estimate's line) when the report lacks a constant it needs.
std::vector<EstimateComparison> compare_estimates(const std::vector<Estimate>& estimates, const ConstantsReport& report,
                                                  const RobotModel& robot);

// {name: {estimate (as written), lower, upper, sense, proven, verdict}}.
nlohmann::json estimates_to_json(const std::vector<EstimateComparison>& comparisons);

}  // namespace fbv
