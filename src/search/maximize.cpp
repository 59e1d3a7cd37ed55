#include "fbv/search/maximize.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <queue>

namespace fbv::bnb {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

namespace {

struct Node {
  std::int16_t split = -1;
  std::int32_t first_child = -1;  // children are first_child and first_child + 1
  double upper = kInf;
};

struct OpenBox {
  std::int32_t node;
  double upper;
  Box box;
  std::vector<Interval> gradient;
};

struct ByUpper {
  bool operator()(const OpenBox& a, const OpenBox& b) const {
    if (a.upper != b.upper) return a.upper < b.upper;
    return a.node > b.node;  // ties: older node first, for determinism
  }
};

// Smear rule: the side along which the objective may vary most; widest (relative to the
// domain) when there is no gradient.
int choose_split(const Box& box, const std::vector<Interval>& gradient, const Box& domain) {
  int best = -1;
  double best_score = -1;
  for (int i = 0; i < static_cast<int>(box.size()); ++i) {
    if (!splittable(box, i)) continue;
    const double w = box[i].width();
    double score = gradient.empty() ? w / std::max(domain[i].width(), 1e-300) : gradient[i].magnitude() * w;
    if (!std::isfinite(score)) score = std::numeric_limits<double>::max();
    if (score > best_score) best_score = score, best = i;
  }
  return best;
}

struct Child {
  Box box;
  Evaluation eval;
  std::vector<double> probe;  // the box midpoint
  double probe_estimate;
};

struct SplitResult {
  int dim = -1;  // -1: the box cannot be split any more
  Child children[2];
};

SplitResult split_and_evaluate(const Objective& f, const OpenBox& open, const Box& domain) {
  RoundingScope rounding;  // per task: TBB workers do not inherit the caller's mode
  SplitResult r;
  r.dim = choose_split(open.box, open.gradient, domain);
  if (r.dim < 0) return r;
  auto [left, right] = bisect(open.box, r.dim);
  Box halves[2] = {std::move(left), std::move(right)};
  for (int c = 0; c < 2; ++c) {
    Child& child = r.children[c];
    child.box = std::move(halves[c]);
    child.eval = f.evaluate(child.box);
    child.probe = midpoint(child.box);
    child.probe_estimate = f.estimate(child.probe);
  }
  return r;
}

// Compass search on the fast estimate, inside the domain: cheap, derivative-free, good enough
// to move a witness from a box midpoint to the nearby local maximum.
std::vector<double> local_search(const Objective& f, std::vector<double> x, const Box& domain) {
  const int n = static_cast<int>(x.size());
  std::vector<double> step(n);
  for (int i = 0; i < n; ++i) step[i] = 0.05 * domain[i].width();
  double fx = f.estimate(x);
  for (int evaluations = 0; evaluations < 400 * n;) {
    bool improved = false;
    for (int i = 0; i < n; ++i) {
      for (double sign : {1.0, -1.0}) {
        std::vector<double> y = x;
        y[i] = std::clamp(x[i] + sign * step[i], domain[i].lower(), domain[i].upper());
        const double fy = f.estimate(y);
        ++evaluations;
        if (fy > fx) {
          x = std::move(y), fx = fy, improved = true;
          break;
        }
      }
    }
    if (!improved) {
      double largest = 0;
      for (int i = 0; i < n; ++i) largest = std::max(largest, (step[i] *= 0.5) / std::max(domain[i].width(), 1e-300));
      if (largest < 1e-10) break;
    }
  }
  return x;
}

class Progress {
 public:
  Progress(const Options& o) : on_(o.progress && isatty(STDERR_FILENO)), label_(o.label), target_(o.relative_gap) {}
  void update(std::size_t boxes, double gap, bool force = false) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    if (!std::isfinite(gap) || gap <= 0) gap = std::isfinite(gap) ? target_ : 1.0;
    if (first_gap_ < 0) first_gap_ = std::max(gap, target_ * 10);
    const double done = std::clamp(std::log(first_gap_ / gap) / std::log(first_gap_ / target_), 0.0, 1.0);
    const int filled = static_cast<int>(done * 20);
    std::fprintf(stderr, "\r%-22s [%.*s%*s] boxes %-9zu gap %.2e", label_.c_str(), filled,
                 "####################", 20 - filled, "", boxes, gap);
  }
  ~Progress() {
    if (on_) std::fprintf(stderr, "\r%*s\r", 80, "");
  }

 private:
  bool on_;
  std::string label_;
  double target_;
  double first_gap_ = -1;
  std::chrono::steady_clock::time_point last_{};
};

void write_preorder(const std::vector<Node>& nodes, Cover& cover) {
  std::vector<std::int32_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes[stack.back()];
    stack.pop_back();
    cover.splits.push_back(n.split);
    if (n.split < 0) {
      cover.leaf_bound.push_back(n.upper);
    } else {
      stack.push_back(n.first_child + 1);  // right after left
      stack.push_back(n.first_child);
    }
  }
}

}  // namespace

Result maximize(const Objective& f, const Box& domain, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::optional<tbb::global_control> threads;
  if (options.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, options.threads);

  RoundingScope rounding;
  Result result;
  Progress progress(options);
  std::vector<Node> nodes(1);
  std::priority_queue<OpenBox, std::vector<OpenBox>, ByUpper> open;

  double lower = -kInf;
  const double incumbent = options.incumbent.value_or(-kInf);
  std::vector<double> witness = midpoint(domain);
  std::vector<std::pair<std::string, double>> witness_parameters;
  // The best estimate a rigorous evaluation has confirmed: a probe is tried as a witness when
  // its estimate beats it. Crediting the estimate alone would stop the search at a point where
  // the estimate is high and the rigorous value is not (at a kink, the estimate takes one
  // branch and the enclosure the hull of both), and better probes would never be tried.
  double best_estimate = -kInf;
  // A witness counts only through a rigorous evaluation at its point.
  auto try_witness = [&](const std::vector<double>& x) {
    const Witness w = f.witness(x);
    if (!w.valid) return;
    best_estimate = std::max(best_estimate, std::min(f.estimate(w.point), w.value.lower()));
    if (w.value.lower() > lower) lower = w.value.lower(), witness = w.point, witness_parameters = w.parameters;
  };

  {
    Evaluation root = f.evaluate(domain);
    nodes[0].upper = root.infeasible ? -kInf : std::min(root.value.upper(), options.inherited_bound.value_or(kInf));
    open.push({0, nodes[0].upper, domain, std::move(root.gradient)});
    try_witness(witness);
    try_witness(local_search(f, witness, domain));
    result.boxes = 1;
  }

  auto note_milestones = [&](double gap) {
    for (const double m : kMilestoneGaps)
      if (gap <= m && (result.milestones.empty() || result.milestones.back().gap > m))
        result.milestones.push_back({m, elapsed(), result.boxes});
  };
  double closed_upper = -kInf;
  result.status = Status::kGapReached;
  std::vector<OpenBox> batch;
  std::vector<SplitResult> splits;
  if (nodes[0].upper == -kInf) open.pop();  // nothing feasible at all
  while (!open.empty()) {
    const double upper = std::max(open.top().upper, closed_upper);
    const double known = std::max(lower, incumbent);
    const double gap = relative_gap(known, upper);
    progress.update(result.boxes, gap);
    note_milestones(gap);
    if (gap <= options.relative_gap || upper - known <= options.absolute_gap) break;
    if (result.boxes >= options.max_boxes ||
        (options.time_limit_seconds > 0 && elapsed() > options.time_limit_seconds)) {
      result.status = Status::kBudgetExhausted;
      break;
    }
    batch.clear();
    while (!open.empty() && batch.size() < options.batch_size) {
      batch.push_back(open.top());
      open.pop();
    }
    splits.assign(batch.size(), SplitResult{});
    tbb::parallel_for(std::size_t(0), batch.size(), [&](std::size_t i) { splits[i] = split_and_evaluate(f, batch[i], domain); });

    std::optional<std::vector<double>> new_best;
    double new_best_estimate = -kInf;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      OpenBox& parent = batch[i];
      SplitResult& s = splits[i];
      if (s.dim < 0) {  // too small to split: a final leaf with its bound
        closed_upper = std::max(closed_upper, parent.upper);
        continue;
      }
      Node& p = nodes[parent.node];
      p.split = static_cast<std::int16_t>(s.dim);
      p.first_child = static_cast<std::int32_t>(nodes.size());
      for (Child& c : s.children) {
        const auto id = static_cast<std::int32_t>(nodes.size());
        Node n;
        // A child's bound never needs to exceed its parent's (both are valid on the child).
        n.upper = c.eval.infeasible ? -kInf : std::min(c.eval.value.upper(), parent.upper);
        nodes.push_back(n);
        ++result.boxes;
        if (!c.eval.infeasible && c.probe_estimate > std::max(best_estimate, new_best_estimate))
          new_best_estimate = c.probe_estimate, new_best = c.probe;
        if (n.upper <= std::max(lower, incumbent))
          closed_upper = std::max(closed_upper, n.upper);  // pruned: cannot hold the maximum
        else
          open.push({id, n.upper, std::move(c.box), std::move(c.eval.gradient)});
      }
    }
    if (new_best) {
      try_witness(*new_best);
      try_witness(local_search(f, *new_best, domain));
    }
  }

  // Leaves still open keep their bounds; the certified upper bound is the largest leaf bound.
  double upper = closed_upper;
  while (!open.empty()) {
    upper = std::max(upper, open.top().upper);
    nodes[open.top().node].upper = open.top().upper;
    open.pop();
  }
  progress.update(result.boxes, relative_gap(lower, upper), true);
  note_milestones(relative_gap(lower, upper));
  result.lower = lower;
  result.upper = upper;
  result.witness = witness;
  result.witness_parameters = witness_parameters;
  result.seconds = elapsed();
  result.cover.domain = domain;
  write_preorder(nodes, result.cover);
  return result;
}

namespace {

class Negated : public Objective {
 public:
  explicit Negated(const Objective& f) : f_(f) {}
  int dimension() const override { return f_.dimension(); }
  Evaluation evaluate(const Box& box) const override {
    Evaluation e = f_.evaluate(box);
    e.value = -e.value;
    for (auto& g : e.gradient) g = -g;
    return e;
  }
  double estimate(std::span<const double> x) const override { return -f_.estimate(x); }
  Witness witness(std::span<const double> probe) const override {
    Witness w = f_.witness(probe);
    w.value = -w.value;
    return w;
  }

 private:
  const Objective& f_;
};

}  // namespace

Result minimize(const Objective& f, const Box& domain, const Options& options) {
  Options negated = options;
  if (options.incumbent) negated.incumbent = -*options.incumbent;
  if (options.inherited_bound) negated.inherited_bound = -*options.inherited_bound;
  Result r = maximize(Negated(f), domain, negated);
  std::swap(r.lower, r.upper);
  r.lower = -r.lower;
  r.upper = -r.upper;
  r.cover.minimizing = true;
  for (double& b : r.cover.leaf_bound) b = -b;
  return r;
}

}  // namespace fbv::bnb
