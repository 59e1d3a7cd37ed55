// The plan of a sharded search: a constant's problem domain cut into M pieces by the covers' own
// bisection rule, so that a piece's cover grafted at its leaf is a cover of the whole domain that
// `fbverify check` replays like any other. The tree depends on the domain and M only: every
// worker re-derives the same pieces (docs/scale-out.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fbv/bnb/box.hpp"
#include "fbv/bnb/cover.hpp"
#include "fbv/bnb/objective.hpp"

namespace fbv::shard {

struct PlanTree {
  bnb::Box domain;
  std::vector<std::int16_t> splits;  // preorder, as Cover::splits: -1 a piece
  std::vector<bnb::Box> pieces;      // the leaves in preorder: piece j is pieces[j]
};

// Bisects the leaf of largest width (its widest splittable side; ties: the first leaf in
// preorder, then the lowest dimension) until there are `pieces` leaves. Throws
// std::invalid_argument when pieces is 0 or the domain cannot be cut that often.
PlanTree plan_tree(const bnb::Box& domain, std::size_t pieces);

// For each piece, the bound of f it inherits from the plan nodes above it, each node's bound the
// tighter of its own enclosure and its parent's, as a replay of the grafted cover computes them
// (an upper bound when maximising, a lower one when minimising): the search of the piece starts
// from it (bnb::Options::inherited_bound), or its cover would not replay bit for bit.
std::vector<double> inherited_bounds(const PlanTree& plan, const bnb::Objective& f, bool minimizing);

// The plan's preorder with piece j's leaf replaced by piece_covers[j]'s splits and leaf bounds:
// a cover of plan.domain. Throws std::invalid_argument unless there is one cover per piece, each
// over its piece's box.
bnb::Cover graft(const PlanTree& plan, const std::vector<bnb::Cover>& piece_covers, bool minimizing);

}  // namespace fbv::shard
