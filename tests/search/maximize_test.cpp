#include "fbv/search/maximize.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fbv/bnb/function_objective.hpp"

namespace fbv::bnb {
namespace {

Box box2(double lo0, double hi0, double lo1, double hi1) { return {Interval(lo0, hi0), Interval(lo1, hi1)}; }

// Known maxima: interior smooth, on a box edge, at a kink, periodic with several maxima.
const auto kBowl = [](auto x) { return -(sqr(x[0] - 0.3) + sqr(x[1] + 0.2)) * 4.0 + 1.0; };
const auto kRamp = [](auto x) { return x[0] * 2.0 + x[1]; };
const auto kKink = [](auto x) { return -(abs(x[0] - 0.25) + abs(x[1])) + 3.0; };
const auto kWaves = [](auto x) { return sin(x[0]) * cos(x[1]) + x[0] * 0.01; };

template <class F>
void expect_maximum(F f, const Box& domain, double truth, double gap = 1e-6) {
  auto obj = make_objective(f, 2);
  Options o;
  o.relative_gap = gap;
  const Result r = maximize(obj, domain, o);
  EXPECT_EQ(r.status, Status::kGapReached);
  EXPECT_LE(r.lower, truth);
  EXPECT_GE(r.upper, truth);
  EXPECT_LE(relative_gap(r.lower, r.upper), gap);
  EXPECT_NEAR(f(std::vector<double>(r.witness)), truth, 1e-4 * std::max(1.0, std::fabs(truth)));
}

TEST(BranchAndBound, InteriorMaximum) { expect_maximum(kBowl, box2(-1, 1, -1, 1), 1.0); }
TEST(BranchAndBound, MaximumOnBoxEdge) { expect_maximum(kRamp, box2(0, 2, -1, 0.5), 4.5); }
TEST(BranchAndBound, MaximumAtKink) { expect_maximum(kKink, box2(-1, 1, -1, 1), 3.0); }
// sin(x) cos(y) + 0.01 x on [-7, 7]^2 has many local maxima; the global one is at
// y = +-pi, x = 3pi/2 + asin(0.01) (where cos x = 0.01).
double waves_maximum() {
  const double x = 1.5 * M_PI + std::asin(0.01);
  return -std::sin(x) + 0.01 * x;
}

TEST(BranchAndBound, SeveralLocalMaxima) { expect_maximum(kWaves, box2(-7, 7, -7, 7), waves_maximum(), 1e-5); }

TEST(BranchAndBound, MinimizeIsNegatedMaximize) {
  auto obj = make_objective(kBowl, 2);
  const Result r = minimize(obj, box2(-1, 1, -1, 1), Options{});
  // Minimum of the bowl on the square: at the corner (-1, 1): 1 - 4(1.69 + 1.44).
  const double truth = 1.0 - 4.0 * (1.69 + 1.44);
  EXPECT_LE(r.lower, truth);
  EXPECT_GE(r.upper, truth);
  EXPECT_TRUE(r.cover.minimizing);
  EXPECT_LE(relative_gap(r.lower, r.upper), 1e-3);
}

// An objective whose bound is infinite on wide boxes (a pole enclosed as the whole line): the
// search must go on, not stop at the root with gap 0 (inf/inf was NaN, clamped to 0).
class InfiniteOnWideBoxes : public Objective {
 public:
  int dimension() const override { return 1; }
  Evaluation evaluate(const Box& b) const override {
    Evaluation e;
    e.value = b[0].width() > 0.25 ? Interval(-kInfinity, kInfinity) : b[0] * 0.0 + Interval(1.0);
    return e;
  }
  double estimate(std::span<const double>) const override { return 1.0; }
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
};

TEST(BranchAndBound, AnInfiniteEndIsNeverAReachedGap) {
  EXPECT_EQ(relative_gap(1.0, std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
  EXPECT_EQ(relative_gap(-std::numeric_limits<double>::infinity(), 1.0), std::numeric_limits<double>::infinity());
  const Result r = maximize(InfiniteOnWideBoxes(), Box{Interval(0.0, 1.0)}, Options{});
  EXPECT_GT(r.boxes, 1u);
  EXPECT_EQ(r.upper, 1.0);
  EXPECT_EQ(r.status, Status::kGapReached);
}

TEST(BranchAndBound, BudgetExhaustedStillEncloses) {
  auto obj = make_objective(kWaves, 2);
  Options o;
  o.relative_gap = 1e-12;
  o.max_boxes = 50;
  const Result r = maximize(obj, box2(-7, 7, -7, 7), o);
  EXPECT_EQ(r.status, Status::kBudgetExhausted);
  const double truth = waves_maximum();
  EXPECT_LE(r.lower, truth);
  EXPECT_GE(r.upper, truth);
  EXPECT_GT(relative_gap(r.lower, r.upper), 1e-12);
}

// Every milestone is a gap that was proven on the way: coarsest first, at non-decreasing times
// and box counts, and none finer than the gap the search ended with.
TEST(BranchAndBound, MilestonesAreTheCoarserGapsReachedOnTheWay) {
  auto obj = make_objective(kWaves, 2);
  Options o;
  o.relative_gap = 1e-4;
  const Result r = maximize(obj, box2(-7, 7, -7, 7), o);
  ASSERT_EQ(r.status, Status::kGapReached);
  ASSERT_EQ(r.milestones.size(), std::size(kMilestoneGaps));
  for (std::size_t i = 0; i < r.milestones.size(); ++i) {
    EXPECT_EQ(r.milestones[i].gap, kMilestoneGaps[i]);
    EXPECT_LE(r.milestones[i].boxes, r.boxes);
    EXPECT_LE(r.milestones[i].seconds, r.seconds);
    if (i > 0) {
      EXPECT_GE(r.milestones[i].boxes, r.milestones[i - 1].boxes);
    }
  }
  o.relative_gap = 1e-12;
  o.max_boxes = 50;
  const Result cut = maximize(obj, box2(-7, 7, -7, 7), o);
  for (const GapMilestone& m : cut.milestones) EXPECT_GE(m.gap, relative_gap(cut.lower, cut.upper));
  EXPECT_LT(cut.milestones.size(), std::size(kMilestoneGaps));
}

TEST(BranchAndBound, OneAndTwoThreadsAgree) {
  auto obj = make_objective(kWaves, 2);
  Options o;
  o.relative_gap = 1e-7;
  o.threads = 1;
  const Result a = maximize(obj, box2(-7, 7, -7, 7), o);
  o.threads = 2;
  const Result b = maximize(obj, box2(-7, 7, -7, 7), o);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_EQ(a.boxes, b.boxes);
  EXPECT_EQ(a.cover.splits, b.cover.splits);
  EXPECT_EQ(a.cover.leaf_bound, b.cover.leaf_bound);
}

TEST(BranchAndBound, CoverIsACompleteTree) {
  auto obj = make_objective(kKink, 2);
  const Result r = maximize(obj, box2(-1, 1, -1, 1), Options{});
  // In preorder, a full binary tree has one more leaf than internal nodes.
  std::size_t leaves = 0, internal = 0;
  for (auto s : r.cover.splits) (s < 0 ? leaves : internal)++;
  EXPECT_EQ(leaves, internal + 1);
  EXPECT_EQ(leaves, r.cover.leaf_bound.size());
  for (double b : r.cover.leaf_bound) EXPECT_LE(b, r.upper);
}

// One piece of a problem searched with another piece's witness value as the incumbent (a shard
// of `run-shard`): the waves' global maximum (x ~ 3 pi / 2) lies outside the piece x <= 0, whose
// own maximum is about 0.984. Knowing the larger value is reached elsewhere, the piece needs no
// tight bound of its own: it stops once its bound is below it, and still reports its own witness.
TEST(BranchAndBound, AnIncumbentStopsAPieceEarlierAndKeepsItsOwnLowerBound) {
  auto obj = make_objective(kWaves, 2);
  const Box piece = box2(-7, 0, -7, 7);
  Options o;
  o.relative_gap = 1e-9;
  o.max_boxes = 100'000;
  const Result alone = maximize(obj, piece, o);
  o.incumbent = waves_maximum();
  const Result shared = maximize(obj, piece, o);
  EXPECT_LT(shared.boxes, alone.boxes / 10);
  EXPECT_EQ(shared.status, Status::kGapReached);
  EXPECT_LE(shared.lower, alone.upper);  // its own witness, within the piece's maximum
  EXPECT_GE(shared.upper, alone.lower);
  EXPECT_LT(shared.upper, *o.incumbent);
  EXPECT_NEAR(shared.lower, kWaves(std::vector<double>(shared.witness)), 1e-12);  // f at its own witness
  EXPECT_GT(shared.lower, 0.9);
  std::size_t leaves = 0;
  double largest = -std::numeric_limits<double>::infinity();
  for_each_leaf(shared.cover, [&](const Box& leaf, double bound) {
    ++leaves;
    largest = std::max(largest, bound);
    EXPECT_GE(bound, obj.estimate(midpoint(leaf)) - 1e-12);  // still a bound of f on its leaf
  });
  EXPECT_EQ(leaves, shared.cover.leaf_bound.size());
  EXPECT_EQ(largest, shared.upper);
}

// minimize() takes the incumbent in terms of f too: a value the minimum is known to reach. The
// waves are odd, so their minimum is -waves_maximum(), at x ~ -3 pi / 2, outside the piece x >= 0.
TEST(BranchAndBound, MinimizeTakesTheIncumbentInTermsOfF) {
  auto obj = make_objective(kWaves, 2);
  const Box piece = box2(0, 7, -7, 7);
  Options o;
  o.relative_gap = 1e-9;
  o.max_boxes = 100'000;
  const Result alone = minimize(obj, piece, o);
  o.incumbent = -waves_maximum();
  const Result shared = minimize(obj, piece, o);
  EXPECT_LT(shared.boxes, alone.boxes / 10);
  EXPECT_GT(shared.lower, *o.incumbent);
  EXPECT_GE(shared.upper, alone.lower);
  EXPECT_NEAR(shared.upper, kWaves(std::vector<double>(shared.witness)), 1e-12);
  EXPECT_LT(shared.upper, -0.9);
}

}  // namespace
}  // namespace fbv::bnb
