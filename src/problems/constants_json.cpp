#include "fbv/problems/constants_json.hpp"

namespace fbv {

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
  if (const auto k = derived_k(report))
    j["derived"]["k"] = {{"lower", k->lower},
                         {"upper", k->upper},
                         {"sense", "supremum"},
                         {"status", k->proven ? "derived" : "not_proven"},
                         {"formula", "k_g + k_K k_x (42)"}};
  return j;
}

nlohmann::json interval_json(const Interval& x) { return nlohmann::json::array({x.lower(), x.upper()}); }

}  // namespace fbv
