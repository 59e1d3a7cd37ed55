#include "fbv/constants/estimates.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "fbv/core/rounding.hpp"
#include "fbv/model/yaml_input.hpp"

namespace fbv {
namespace {

// An estimate printed to 6 significant digits matches an end it rounds to; an exact quantity
// printed in full matches to about 1e-9.
constexpr double kAttainedTolerance = 1e-6, kValueTolerance = 1e-9;

bool within(const Interval& estimate, double end, double tolerance) {
  RoundingScope rounding;
  return abs(estimate - Interval(end)).upper() <= tolerance * std::fabs(end);
}

std::string known_names() {
  std::string s;
  for (const ConstantInfo& c : constant_table()) s += std::string(c.name) + ", ";
  return s + "k or total_mass";
}

}  // namespace

const char* to_string(EstimateVerdict v) {
  switch (v) {
    case EstimateVerdict::kMatchesAttained: return "matches_attained";
    case EstimateVerdict::kUnderEstimate: return "under_estimate";
    case EstimateVerdict::kOverEstimate: return "over_estimate";
    case EstimateVerdict::kValidBound: return "valid_bound";
    case EstimateVerdict::kInsideEnclosure: return "inside_enclosure";
    case EstimateVerdict::kNoProvenBound: return "no_proven_bound";
    case EstimateVerdict::kMatchesValue: return "matches_value";
    case EstimateVerdict::kDiffersFromValue: return "differs_from_value";
  }
  return "";
}

const char* describe(EstimateVerdict v) {
  switch (v) {
    case EstimateVerdict::kMatchesAttained: return "matches the attained value";
    case EstimateVerdict::kUnderEstimate: return "not a bound: below the attained value";
    case EstimateVerdict::kOverEstimate: return "not a bound: above the attained value";
    case EstimateVerdict::kValidBound: return "a valid bound: beyond the proven end (conservative)";
    case EstimateVerdict::kInsideEnclosure: return "undecided: inside the enclosure at this budget";
    case EstimateVerdict::kNoProvenBound: return "undecidable: no bound is proven on this domain";
    case EstimateVerdict::kMatchesValue: return "matches";
    case EstimateVerdict::kDiffersFromValue: return "differs";
  }
  return "";
}

EstimateVerdict classify_estimate(const Interval& estimate, const Enclosure& e) {
  if (!e.sense) {
    const double distance = std::max(e.lower - estimate.upper(), estimate.lower() - e.upper);
    return distance <= kValueTolerance * std::max(std::fabs(e.lower), std::fabs(e.upper)) ? EstimateVerdict::kMatchesValue
                                                                                          : EstimateVerdict::kDiffersFromValue;
  }
  const bool supremum = *e.sense == Sense::kSupremum;
  const double attained = supremum ? e.lower : e.upper, proven = supremum ? e.upper : e.lower;
  if (within(estimate, attained, kAttainedTolerance)) return EstimateVerdict::kMatchesAttained;
  if (supremum && estimate.upper() < attained) return EstimateVerdict::kUnderEstimate;
  if (!supremum && estimate.lower() > attained) return EstimateVerdict::kOverEstimate;
  if (!e.proven) return EstimateVerdict::kNoProvenBound;
  if (supremum ? estimate.lower() >= proven : estimate.upper() <= proven) return EstimateVerdict::kValidBound;
  return EstimateVerdict::kInsideEnclosure;
}

std::vector<Estimate> read_estimates(const std::filesystem::path& file) {
  const YamlInput in(file);
  in.require_map(in.root(), "the estimates file (a map from constant names to numbers)");
  std::vector<Estimate> out;
  for (const auto& entry : in.root()) {
    Estimate e;
    e.name = in.key(entry.first);
    e.where = in.location(entry.first);
    if (const auto id = constant_id_of(e.name)) e.quantity = *id;
    else if (e.name == "k") e.quantity = DerivedQuantity::kK;
    else if (e.name == "total_mass") e.quantity = DerivedQuantity::kTotalMass;
    else throw in.error(entry.first, "'" + e.name + "' is not a constant fbverify computes: use one of " + known_names());
    if (std::any_of(out.begin(), out.end(), [&](const Estimate& o) { return o.name == e.name; }))
      throw in.error(entry.first, "'" + e.name + "' is estimated twice: keep one");
    e.text = in.text(entry.second);
    e.value = in.number(entry.second, e.name);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<ConstantId> constants_needed(const std::vector<Estimate>& estimates) {
  std::vector<ConstantId> ids;
  const auto add = [&](ConstantId id) {
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  };
  for (const Estimate& e : estimates) {
    if (const auto* id = std::get_if<ConstantId>(&e.quantity)) add(*id);
    else if (std::get<DerivedQuantity>(e.quantity) == DerivedQuantity::kK)
      for (const ConstantId id : {ConstantId::kKg, ConstantId::kKK, ConstantId::kKx}) add(id);
  }
  return ids;
}

std::vector<EstimateComparison> compare_estimates(const std::vector<Estimate>& estimates, const ConstantsReport& report,
                                                  const RobotModel& robot) {
  std::vector<EstimateComparison> out;
  for (const Estimate& e : estimates) {
    Enclosure enclosure;
    if (const auto* id = std::get_if<ConstantId>(&e.quantity)) {
      const CertifiedConstant* c = report.find(*id);
      if (!c) throw InputError(e.where, fmt::format("{} was not computed: add --only {}", e.name, e.name));
      enclosure = {c->lower, c->upper, c->sense(), c->valid};
    } else if (std::get<DerivedQuantity>(e.quantity) == DerivedQuantity::kK) {
      const auto k = derived_k(report);
      if (!k) throw InputError(e.where, "k needs k_g, k_K and k_x, which were not all computed: add them with --only");
      enclosure = {k->lower, k->upper, Sense::kSupremum, k->proven};
    } else {
      enclosure = {robot.total_mass.lower(), robot.total_mass.upper(), std::nullopt, true};
    }
    out.push_back({e, enclosure, classify_estimate(e.value, enclosure)});
  }
  return out;
}

nlohmann::json estimates_to_json(const std::vector<EstimateComparison>& comparisons) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : comparisons) {
    const auto& s = c.enclosure.sense;
    j[c.estimate.name] = {{"estimate", c.estimate.text},
                          {"lower", c.enclosure.lower},
                          {"upper", c.enclosure.upper},
                          {"sense", !s ? "value" : *s == Sense::kSupremum ? "supremum" : "infimum"},
                          {"proven", c.enclosure.proven},
                          {"verdict", to_string(c.verdict)}};
  }
  return j;
}

}  // namespace fbv
