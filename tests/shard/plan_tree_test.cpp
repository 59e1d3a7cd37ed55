#include "fbv/shard/plan_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fbv/bnb/function_objective.hpp"
#include "fbv/core/rounding.hpp"
#include "fbv/search/maximize.hpp"

namespace fbv::shard {
namespace {

bnb::Box box3() { return {Interval(-1, 3), Interval(0, 1), Interval(-0.5, 0.25)}; }

bool inside(const bnb::Box& b, const std::vector<double>& x) {
  for (std::size_t i = 0; i < b.size(); ++i)
    if (!b[i].contains(x[i])) return false;
  return true;
}

TEST(PlanTree, PiecesTileTheDomainExactly) {
  const bnb::Box domain = box3();
  const PlanTree plan = plan_tree(domain, 13);
  ASSERT_EQ(plan.pieces.size(), 13u);
  std::size_t leaves = 0;
  for (auto s : plan.splits) leaves += s < 0;
  EXPECT_EQ(leaves, 13u);
  std::mt19937_64 rng(17);
  for (int k = 0; k < 20000; ++k) {
    std::vector<double> x;
    for (const Interval& side : domain) x.push_back(std::uniform_real_distribution<double>(side.lower(), side.upper())(rng));
    const auto holding = std::count_if(plan.pieces.begin(), plan.pieces.end(), [&](const bnb::Box& b) { return inside(b, x); });
    EXPECT_EQ(holding, 1) << "x = (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  }
  double volume = 0;
  for (const bnb::Box& b : plan.pieces) volume += b[0].width() * b[1].width() * b[2].width();
  EXPECT_NEAR(volume, 4 * 1 * 0.75, 1e-12);
}

TEST(PlanTree, IsDeterministicAndCutsTheWidestLeafFirstInPreorder) {
  EXPECT_EQ(plan_tree(box3(), 9).splits, plan_tree(box3(), 9).splits);
  // [0,4]x[0,1]: the first cut halves side 0; both halves are 2 wide, the first in preorder is cut.
  const PlanTree plan = plan_tree({Interval(0, 4), Interval(0, 1)}, 3);
  ASSERT_EQ(plan.pieces.size(), 3u);
  EXPECT_EQ(plan.pieces[0][0], Interval(0, 1));
  EXPECT_EQ(plan.pieces[1][0], Interval(1, 2));
  EXPECT_EQ(plan.pieces[2][0], Interval(2, 4));
  EXPECT_EQ(plan.splits, (std::vector<std::int16_t>{0, 0, -1, -1, -1}));
  // Ties between sides: the lowest dimension.
  const PlanTree square = plan_tree({Interval(0, 1), Interval(0, 1)}, 2);
  EXPECT_EQ(square.splits.front(), 0);
  EXPECT_THROW(plan_tree({Interval(1, 1)}, 2), std::invalid_argument);
}

// The pieces are the boxes a replay of the plan's splits rebuilds under round-upward, as
// `fbverify check` does, even when the plan is made outside a rounding scope. The ends of
// [-pi, pi] make the midpoints inexact deep in the tree (the planar model's merged covers did
// not replay from 33 pieces on).
TEST(PlanTree, PiecesAreTheBoxesAReplayRebuilds) {
  const bnb::Box domain = {Interval(-3.141592653589793, 3.141592653589793), Interval(-1.4, 1.4), Interval(-0.1, 0.3)};
  const PlanTree plan = plan_tree(domain, 128);
  RoundingScope rounding;
  std::vector<bnb::Box> stack{domain};
  std::size_t piece = 0;
  for (const std::int16_t split : plan.splits) {
    bnb::Box box = stack.back();
    stack.pop_back();
    if (split < 0) {
      EXPECT_EQ(box, plan.pieces[piece]) << "piece " << piece;
      ++piece;
      continue;
    }
    auto [left, right] = bnb::bisect(box, split);
    stack.push_back(right);
    stack.push_back(left);
  }
  EXPECT_EQ(piece, 128u);
}

const auto kWave = [](auto x) { return sin(x[0] * 3.0) * cos(x[1]) + x[0] * 0.1; };

// What `fbverify check` does to a cover: every node re-evaluated, its bound the tighter of its
// own and its parent's; the leaves' bounds in preorder.
std::vector<double> replayed_leaves(const bnb::Objective& f, const bnb::Cover& cover) {
  RoundingScope rounding;
  struct Node {
    bnb::Box box;
    double inherited;
  };
  std::vector<Node> stack{{cover.domain, INFINITY}};
  std::vector<double> leaves;
  for (const auto split : cover.splits) {
    Node n = std::move(stack.back());
    stack.pop_back();
    const double bound = std::fmin(f.evaluate(n.box).value.upper(), n.inherited);
    if (split < 0) {
      leaves.push_back(bound);
      continue;
    }
    auto [l, r] = bnb::bisect(n.box, split);
    stack.push_back({std::move(r), bound});
    stack.push_back({std::move(l), bound});
  }
  return leaves;
}

TEST(PlanTree, TheGraftedCoverReplaysBitForBitWithTheSumOfThePiecesLeaves) {
  auto f = bnb::make_objective(kWave, 2);
  const bnb::Box domain{Interval(-2, 2), Interval(-1, 1.5)};
  const PlanTree plan = plan_tree(domain, 7);
  const std::vector<double> inherited = inherited_bounds(plan, f, false);
  std::vector<bnb::Cover> covers;
  std::size_t piece_leaves = 0;
  double upper = -INFINITY;
  for (std::size_t j = 0; j < plan.pieces.size(); ++j) {
    bnb::Options o;
    o.max_boxes = 300;
    o.inherited_bound = inherited[j];
    const bnb::Result r = bnb::maximize(f, plan.pieces[j], o);
    piece_leaves += r.cover.leaf_bound.size();
    upper = std::max(upper, r.upper);
    covers.push_back(r.cover);
  }
  const bnb::Cover whole = graft(plan, covers, false);
  std::size_t leaves = 0;
  double largest = -INFINITY;
  bnb::for_each_leaf(whole, [&](const bnb::Box&, double b) { ++leaves, largest = std::max(largest, b); });
  EXPECT_EQ(leaves, piece_leaves);
  EXPECT_EQ(largest, upper);
  EXPECT_EQ(replayed_leaves(f, whole), whole.leaf_bound);
}

TEST(PlanTree, GraftRefusesACoverOfAnotherBox) {
  const PlanTree plan = plan_tree({Interval(0, 1)}, 2);
  bnb::Cover wrong{{Interval(0, 1)}, false, {-1}, {0.0}};
  bnb::Cover right{plan.pieces[1], false, {-1}, {0.0}};
  EXPECT_THROW(graft(plan, {wrong, right}, false), std::invalid_argument);
  EXPECT_THROW(graft(plan, {right}, false), std::invalid_argument);
}

}  // namespace
}  // namespace fbv::shard
