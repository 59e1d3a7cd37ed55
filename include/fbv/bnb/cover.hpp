// Walking a cover (the bisection tree of a branch-and-bound run) leaf by leaf. The leaves
// partition the domain exactly: every split is bisect() at the box midpoint.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <vector>

#include "fbv/bnb/box.hpp"

namespace fbv::bnb {

// The bisection tree in preorder: for each node, the split dimension, or -1 for a leaf;
// leaf_bound lists, in the same order, each leaf's certified bound of f: an upper bound when
// maximising, a lower bound when minimising.
struct Cover {
  Box domain;
  bool minimizing = false;
  std::vector<std::int16_t> splits;
  std::vector<double> leaf_bound;
};

// Calls visit(leaf box, leaf bound) in preorder. Throws std::invalid_argument if the split
// sequence is not a complete binary tree over the domain, or a split cannot be made.
inline void for_each_leaf(const Cover& cover, const std::function<void(const Box&, double)>& visit) {
  std::vector<Box> stack{cover.domain};
  std::size_t next_split = 0, next_leaf = 0;
  while (!stack.empty()) {
    Box box = std::move(stack.back());
    stack.pop_back();
    if (next_split >= cover.splits.size()) throw std::invalid_argument("cover: split sequence ends early");
    const int dim = cover.splits[next_split++];
    if (dim < 0) {
      if (next_leaf >= cover.leaf_bound.size()) throw std::invalid_argument("cover: fewer leaf bounds than leaves");
      visit(box, cover.leaf_bound[next_leaf++]);
      continue;
    }
    if (dim >= static_cast<int>(box.size()) || !splittable(box, dim))
      throw std::invalid_argument("cover: invalid split dimension");
    auto [left, right] = bisect(box, dim);
    stack.push_back(std::move(right));
    stack.push_back(std::move(left));
  }
  if (next_split != cover.splits.size() || next_leaf != cover.leaf_bound.size())
    throw std::invalid_argument("cover: trailing splits or leaf bounds");
}

}  // namespace fbv::bnb
