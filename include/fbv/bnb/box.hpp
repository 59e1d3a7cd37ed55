// Boxes (products of intervals) and the one bisection rule every cover uses: split a side at
// its midpoint into [lo, m] and [m, hi]. The certificate checker rebuilds covers with the same
// rule, so a cover is stored as a tree of split dimensions only.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "fbv/core/interval.hpp"

namespace fbv::bnb {

using Box = std::vector<Interval>;

inline std::pair<Box, Box> bisect(const Box& box, int dim) {
  Box left = box, right = box;
  const double m = box[dim].midpoint();
  left[dim] = Interval(box[dim].lower(), m);
  right[dim] = Interval(m, box[dim].upper());
  return {std::move(left), std::move(right)};
}

inline std::vector<double> midpoint(const Box& box) {
  std::vector<double> m(box.size());
  for (std::size_t i = 0; i < box.size(); ++i) m[i] = box[i].midpoint();
  return m;
}

inline Box point_box(std::span<const double> x) {
  Box b;
  b.reserve(x.size());
  for (double v : x) b.emplace_back(v);
  return b;
}

// Whether `box` can still be split along `dim` (its midpoint differs from both ends).
inline bool splittable(const Box& box, int dim) {
  const double m = box[dim].midpoint();
  return box[dim].lower() < m && m < box[dim].upper();
}

}  // namespace fbv::bnb
