// A generic branch-and-bound maximiser of an interval inclusion function over a box.
//
//  * best-first on the upper bound; the certified upper bound is the maximum over the final
//    leaves, the lower bound a rigorous evaluation at a witness point (box midpoints, improved
//    by a local search on the fast point estimate);
//  * bisection by the smear rule (largest |gradient| x width) when the objective supplies a
//    gradient enclosure, else the widest side;
//  * boxes are processed in batches of fixed size in parallel (TBB; each task sets its own
//    rounding mode) and merged in a fixed order, so the same inputs and box budget give the
//    same enclosure whatever the thread count;
//  * the final cover (the bisection tree and every leaf's bound) is returned for replay.
// Minimisation is maximisation of the negated objective (see minimize()).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "fbv/bnb/box.hpp"
#include "fbv/bnb/objective.hpp"
#include "fbv/bnb/result.hpp"

namespace fbv::bnb {

struct Options {
  double relative_gap = 1e-3;
  double absolute_gap = 0.0;       // also stop when upper - lower <= this
  std::size_t max_boxes = 2'000'000;
  double time_limit_seconds = 0;   // 0: none (a time limit makes results timing-dependent)
  std::size_t batch_size = 64;     // fixed: results do not depend on the thread count
  int threads = 0;                 // 0: TBB's default
  bool progress = false;           // a progress line on stderr (only if it is a terminal)
  std::string label;               // shown in the progress line
  // A value the maximum of f over the whole problem is known to reach (another piece's rigorous
  // witness value, when the domain is one piece of it): the gap and pruning tests use the larger
  // of it and this search's own witness value, but Result::lower stays the latter. In terms of f
  // for minimize() too (a value the minimum reaches). Optional rather than -inf by default, since
  // minimize() negates it and "none" is -inf for a maximum but +inf for a minimum.
  std::optional<double> incumbent;
  // A proven upper bound of f over the whole domain known beforehand: the bound of the box that
  // encloses it in a larger cover (a piece of a plan tree). The root's bound is the smaller of it
  // and the root's own, as a replay of the enclosing cover computes it, so that the piece's cover
  // grafted there replays bit for bit. In terms of f for minimize() too (a lower bound there).
  std::optional<double> inherited_bound;
};

Result maximize(const Objective& f, const Box& domain, const Options& options);

// Wraps an objective as its negation, so that minimize() is maximize() of -f; the result is
// returned in terms of f (lower = certified lower bound, upper = value at the witness).
Result minimize(const Objective& f, const Box& domain, const Options& options);

}  // namespace fbv::bnb
