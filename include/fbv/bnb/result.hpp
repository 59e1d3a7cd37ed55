// What a branch-and-bound search returns: the enclosure, its witness, how it ended, and its
// cover for replay.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "fbv/bnb/cover.hpp"

namespace fbv::bnb {

enum class Status { kGapReached, kBudgetExhausted };
const char* to_string(Status s);

// When the search first proved a relative gap of at most `gap` (benchmarks/results/tightness.md
// reads these: one run gives the time to every coarser gap on the way to the target).
struct GapMilestone {
  double gap;
  double seconds;
  std::size_t boxes;
};
inline constexpr double kMilestoneGaps[] = {1e-1, 1e-2, 1e-3};

struct Result {
  double lower = 0;               // f(witness) >= lower (rigorous)
  double upper = 0;               // f(x) <= upper for every x in the domain (rigorous)
  std::vector<double> witness;
  std::vector<std::pair<std::string, double>> witness_parameters;  // Witness::parameters
  Status status = Status::kGapReached;
  std::size_t boxes = 0;          // boxes evaluated
  double seconds = 0;
  std::vector<GapMilestone> milestones;  // the kMilestoneGaps reached, coarsest first
  Cover cover;
};

double relative_gap(double lower, double upper);

}  // namespace fbv::bnb
