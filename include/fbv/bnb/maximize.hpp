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

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fbv/bnb/box.hpp"

namespace fbv::bnb {

struct Evaluation {
  Interval value;                  // encloses f over the box
  std::vector<Interval> gradient;  // encloses grad f over the box; empty if not available
  // The box lies certainly outside the feasible set (e.g. ||x_p|| <= k_x): it is discarded
  // (its leaf bound is -inf when maximising, +inf when minimising) and holds no witness.
  bool infeasible = false;
};

// A point and an enclosure of f there (valid = false: no witness there). Maximisation uses
// value.lower(); the negated objective of minimize() negates the enclosure.
struct Witness {
  std::vector<double> point;
  Interval value;
  bool valid;
  // Whatever else the value was evaluated at (e.g. which admissible payload), to be recorded.
  std::vector<std::pair<std::string, double>> parameters = {};
};

class Objective {
 public:
  virtual ~Objective() = default;
  virtual int dimension() const = 0;
  // Rigorous. Called with round-upward in force, possibly concurrently from several threads.
  virtual Evaluation evaluate(const Box& box) const = 0;
  // Fast point value for the witness search (no rigour needed; never used for a bound).
  virtual double estimate(std::span<const double> x) const = 0;
  // A rigorous witness near `probe`; by default f's enclosure at the probe itself. Objectives
  // whose feasible set has no interior (k_x: equilibria) move the probe onto it.
  virtual Witness witness(std::span<const double> probe) const {
    const Evaluation e = evaluate(point_box(probe));
    return {std::vector<double>(probe.begin(), probe.end()), e.value, !e.infeasible};
  }
};

// The bisection tree in preorder: for each node, the split dimension, or -1 for a leaf;
// leaf_bound lists, in the same order, each leaf's certified bound of f: an upper bound when
// maximising, a lower bound when minimising.
struct Cover {
  Box domain;
  bool minimizing = false;
  std::vector<std::int16_t> splits;
  std::vector<double> leaf_bound;
};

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

struct Options {
  double relative_gap = 1e-3;
  double absolute_gap = 0.0;       // also stop when upper - lower <= this
  std::size_t max_boxes = 2'000'000;
  double time_limit_seconds = 0;   // 0: none (a time limit makes results timing-dependent)
  std::size_t batch_size = 64;     // fixed: results do not depend on the thread count
  int threads = 0;                 // 0: TBB's default
  bool progress = false;           // a progress line on stderr (only if it is a terminal)
  std::string label;               // shown in the progress line
};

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

Result maximize(const Objective& f, const Box& domain, const Options& options);

// Wraps an objective as its negation, so that minimize() is maximize() of -f; the result is
// returned in terms of f (lower = certified lower bound, upper = value at the witness).
Result minimize(const Objective& f, const Box& domain, const Options& options);

double relative_gap(double lower, double upper);

}  // namespace fbv::bnb
