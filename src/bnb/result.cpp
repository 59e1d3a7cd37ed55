#include "fbv/bnb/result.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fbv::bnb {

const char* to_string(Status s) {
  return s == Status::kGapReached ? "gap_reached" : "budget_exhausted";
}

double relative_gap(double lower, double upper) {
  // An infinite end is no enclosure to stop on (inf/inf would be NaN, and max(0, NaN) is 0).
  if (!std::isfinite(lower) || !std::isfinite(upper)) return std::numeric_limits<double>::infinity();
  const double scale = std::max(std::fabs(lower), std::fabs(upper));
  if (scale == 0.0) return 0.0;
  return std::max(0.0, (upper - lower) / scale);
}

}  // namespace fbv::bnb
