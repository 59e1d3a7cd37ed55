// A certified constant of conditions (45)-(50): an enclosure [lower, upper] of the exact
// constant over the model's domain D. For a supremum, `lower` is a rigorous lower bound of the
// value at the witness point and `upper` a proven bound over the whole domain; for an infimum,
// `lower` is the proven bound and `upper` the witness value. The search produces them
// (fbv/constants/constants.hpp), the checker re-derives them from their covers, and the
// conditions read them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fbv/bnb/result.hpp"
#include "fbv/core/interval.hpp"
#include "fbv/problems/constant_id.hpp"

namespace fbv {

struct CertifiedConstant {
  ConstantId id = ConstantId::kLambdaMaxH;
  double lower = 0, upper = 0;
  std::vector<std::pair<std::string, double>> witness;  // coordinate -> value
  bnb::Status status = bnb::Status::kGapReached;
  std::size_t boxes = 0;
  double seconds = 0;
  std::vector<bnb::GapMilestone> milestones;
  std::vector<std::string> cover_coordinates;  // the cover's dimensions, in order
  bnb::Cover cover;
  std::string note;  // e.g. how the domain was restricted, or an analytic shortcut
  bool valid = true;  // false: the enclosure could not be proven (see note); never certify on it

  const char* name() const { return to_string(id); }
  Sense sense() const { return info_of(id).sense; }
  double relative_gap() const { return bnb::relative_gap(lower, upper); }
  // The side of the enclosure that makes the paper's conditions hardest.
  double conservative() const { return sense() == Sense::kSupremum ? upper : lower; }
};

// k = k_g + k_K k_x (42): the bound on the gradient of the arm's gravity and the suspension's
// spring force over D that (46)-(50) use. The one formula the conditions and the printed
// constants share.
template <class S>
S k_of_gravity_and_springs(const S& k_g, const S& k_K, const S& k_x) {
  return k_g + k_K * k_x;
}

struct ConstantsReport {
  std::string model;
  std::vector<std::pair<std::string, Interval>> domain;
  std::vector<CertifiedConstant> constants;

  // get: the caller asked compute_constants for it (std::logic_error otherwise).
  const CertifiedConstant& get(ConstantId id) const;
  const CertifiedConstant* find(ConstantId id) const;  // nullptr: not computed
};

// k (42) over a report's enclosures of k_g, k_K and k_x, rounded outward: from their attained
// values (a lower bound, every term being non-negative) to their proven bounds. nullopt unless
// the report has all three; not proven when one of them is not.
struct DerivedK {
  double lower = 0, upper = 0;
  bool proven = false;
};
std::optional<DerivedK> derived_k(const ConstantsReport& report);

}  // namespace fbv
