#include "fbv/problems/constants_json.hpp"

#include <optional>

namespace fbv {
namespace {

// k (42) from the reported enclosures, rounded outward: from the attained values (a lower bound,
// every term being non-negative) to the proven bounds. Only when all three were computed.
std::optional<nlohmann::json> derived_k(const ConstantsReport& report) {
  const CertifiedConstant *k_g = report.find(ConstantId::kKg), *k_K = report.find(ConstantId::kKK),
                          *k_x = report.find(ConstantId::kKx);
  if (!k_g || !k_K || !k_x) return std::nullopt;
  RoundingScope rounding;
  const auto side = [&](double CertifiedConstant::*end) {
    return k_of_gravity_and_springs(Interval(k_g->*end), Interval(k_K->*end), Interval(k_x->*end));
  };
  const bool proven = k_g->valid && k_K->valid && k_x->valid;
  return nlohmann::json{{"lower", side(&CertifiedConstant::lower).lower()},
                        {"upper", side(&CertifiedConstant::upper).upper()},
                        {"sense", "supremum"},
                        {"status", proven ? "derived" : "not_proven"},
                        {"formula", "k_g + k_K k_x (42)"}};
}

}  // namespace

nlohmann::json constants_to_json(const ConstantsReport& report) {
  nlohmann::json j;
  j["model"] = report.model;
  for (const auto& [name, range] : report.domain) j["domain"][name] = interval_json(range);
  for (const auto& c : report.constants) {
    nlohmann::json& e = j["constants"][c.name()];
    e["lower"] = c.lower;
    e["upper"] = c.upper;
    e["sense"] = c.sense() == Sense::kSupremum ? "supremum" : "infimum";
    e["witness"] = nlohmann::json::object();
    for (const auto& [coordinate, v] : c.witness) e["witness"][coordinate] = v;
    e["status"] = c.valid ? bnb::to_string(c.status) : "not_proven";
    e["boxes"] = c.boxes;
    e["seconds"] = c.seconds;
    e["gap_reached"] = nlohmann::json::array();
    // A search can prove a gap that the reported enclosure does not have (the minima over
    // ||x_p|| <= k_x search the ball of k_x's upper end and report the attained side at its lower
    // end): only the gaps the enclosure has are listed.
    for (const auto& m : c.milestones)
      if (m.gap >= c.relative_gap()) e["gap_reached"].push_back({{"gap", m.gap}, {"seconds", m.seconds}, {"boxes", m.boxes}});
    if (!c.note.empty()) e["note"] = c.note;
  }
  if (const auto k = derived_k(report)) j["derived"]["k"] = *k;
  return j;
}

nlohmann::json interval_json(const Interval& x) { return nlohmann::json::array({x.lower(), x.upper()}); }

}  // namespace fbv
