// What branch and bound maximises: an objective with a rigorous inclusion function over boxes, a
// fast point estimate and rigorous witnesses. The search is fbv/search/maximize.hpp; the
// checker replays covers with the same objectives and no search.
#pragma once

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

}  // namespace fbv::bnb
