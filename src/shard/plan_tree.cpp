#include "fbv/shard/plan_tree.hpp"

#include <cmath>
#include <stdexcept>

#include "fbv/core/rounding.hpp"

namespace fbv::shard {

namespace {

struct Node {
  bnb::Box box;
  int split = -1;
  std::size_t left = 0;  // the right child is left + 1
};

// The side a leaf is cut along and its width; dim -1 when no side can be cut.
std::pair<int, double> widest_side(const bnb::Box& box) {
  int best = -1;
  double width = -1;
  for (int d = 0; d < static_cast<int>(box.size()); ++d)
    if (bnb::splittable(box, d) && box[d].width() > width) best = d, width = box[d].width();
  return {best, width};
}

// Calls visit(node index) in preorder.
template <class Visit>
void preorder(const std::vector<Node>& nodes, Visit visit) {
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    visit(i);
    if (nodes[i].split >= 0) stack.push_back(nodes[i].left + 1), stack.push_back(nodes[i].left);
  }
}

}  // namespace

PlanTree plan_tree(const bnb::Box& domain, std::size_t pieces) {
  if (pieces == 0) throw std::invalid_argument("plan_tree: at least one piece");
  // A midpoint is rounded in the mode in force, and the search and the checker bisect under
  // round-upward: cut in another mode, a piece differs from the box the replay rebuilds by an ulp
  // (from 33 pieces on for the planar model), and the merged cover does not replay.
  RoundingScope rounding;
  std::vector<Node> nodes{{domain}};
  for (std::size_t leaves = 1; leaves < pieces; ++leaves) {
    std::size_t chosen = 0;
    int dim = -1;
    double width = -1;
    preorder(nodes, [&](std::size_t i) {
      if (nodes[i].split >= 0) return;
      const auto [d, w] = widest_side(nodes[i].box);
      if (d >= 0 && w > width) chosen = i, dim = d, width = w;  // strict: the first leaf wins ties
    });
    if (dim < 0) throw std::invalid_argument("plan_tree: the domain cannot be cut into that many pieces");
    auto [left, right] = bnb::bisect(nodes[chosen].box, dim);
    nodes[chosen].split = dim;
    nodes[chosen].left = nodes.size();
    nodes.push_back({std::move(left)});
    nodes.push_back({std::move(right)});
  }
  PlanTree plan;
  plan.domain = domain;
  preorder(nodes, [&](std::size_t i) {
    plan.splits.push_back(static_cast<std::int16_t>(nodes[i].split));
    if (nodes[i].split < 0) plan.pieces.push_back(nodes[i].box);
  });
  return plan;
}

std::vector<double> inherited_bounds(const PlanTree& plan, const bnb::Objective& f, bool minimizing) {
  RoundingScope rounding;  // the objective's contract: round-upward in force
  const double none = minimizing ? -INFINITY : INFINITY;  // no bound at all
  struct Open {
    bnb::Box box;
    double inherited;
  };
  std::vector<Open> stack{{plan.domain, none}};
  std::vector<double> bounds;
  for (const std::int16_t split : plan.splits) {
    Open n = std::move(stack.back());
    stack.pop_back();
    if (split < 0) {
      bounds.push_back(n.inherited);
      continue;
    }
    const bnb::Evaluation e = f.evaluate(n.box);
    const double own = e.infeasible ? -none : (minimizing ? e.value.lower() : e.value.upper());
    const double bound = minimizing ? std::fmax(own, n.inherited) : std::fmin(own, n.inherited);
    auto [left, right] = bnb::bisect(n.box, split);
    stack.push_back({std::move(right), bound});
    stack.push_back({std::move(left), bound});
  }
  return bounds;
}

bnb::Cover graft(const PlanTree& plan, const std::vector<bnb::Cover>& piece_covers, bool minimizing) {
  if (piece_covers.size() != plan.pieces.size()) throw std::invalid_argument("graft: one cover per piece expected");
  bnb::Cover cover;
  cover.domain = plan.domain;
  cover.minimizing = minimizing;
  std::size_t piece = 0;
  for (const std::int16_t split : plan.splits) {
    if (split >= 0) {
      cover.splits.push_back(split);
      continue;
    }
    const bnb::Cover& c = piece_covers[piece];
    if (c.domain != plan.pieces[piece] || c.minimizing != minimizing)
      throw std::invalid_argument("graft: piece " + std::to_string(piece) + "'s cover is not over its piece");
    cover.splits.insert(cover.splits.end(), c.splits.begin(), c.splits.end());
    cover.leaf_bound.insert(cover.leaf_bound.end(), c.leaf_bound.begin(), c.leaf_bound.end());
    ++piece;
  }
  return cover;
}

}  // namespace fbv::shard
