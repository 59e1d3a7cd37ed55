// Certified enclosures versus sampling, on the same functions and domains (issue "Benchmarks
// versus sampling"). For every constant of a model:
//   (a) fbverify's enclosure and wall time (compute_constants, relative gap 1e-3, a time limit
//       per constant);
//   (b) single-start Nelder-Mead from the zero configuration, as the paper's authors did
//       (NLopt LN_NELDERMEAD, bounds = the constant's domain);
//   (c) multi-start Nelder-Mead (uniform starts in the domain, fixed seed);
//   (d) uniform random sampling for the same wall time as fbverify took for that constant.
// The sampled function is the constant's ConstantProblem::estimate (the objective's fast point
// value, mapped to the constant): k_x's is an equilibrium solve (Newton from the point), the
// ball-restricted min_lambda_min_* are NaN outside ||x_p|| <= k_x (upper bound of fbverify's
// enclosure, the ball its proof covers), treated as the worst value by the samplers.
// A sampled value beyond the certified bound would be a soundness bug: such points are
// re-evaluated rigorously (the objective's witness enclosure) and reported.
//
// Prints Markdown on stdout: bench_sampling MODEL [--time-limit S] [--gap G] [--starts N]
//   [--seed S] [--threads T] [--authors CSV [--authors-model MODEL]...]
// --authors: the original authors' constants.csv, tabulated next to fbverify's enclosures for
// MODEL and for each --authors-model (fbverify only, e.g. their configuration of the rover).
#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fbv/constants/constants.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Options {
  std::string model;
  double time_limit = 60;
  double gap = 1e-3;
  int starts = 100;
  unsigned seed = 20240601;
  int threads = 1;
  int max_evaluations = 5000;  // per Nelder-Mead run
  std::string authors;
  std::vector<std::string> authors_models;  // further models whose constants join the authors' table
};

// The best value a sampler saw, and where.
struct Best {
  double value = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> point;
  long evaluations = 0;
  double seconds = 0;
};

class Sampler {
 public:
  explicit Sampler(const fbv::ConstantProblem& p) : p_(p), maximize_(p.sense() == fbv::Sense::kSupremum) {}

  // The constant's function; NaN (infeasible, or no equilibrium found) counts as the worst value.
  double operator()(const double* x, Best& best) const {
    const int n = static_cast<int>(p_.domain.size());
    const double v = p_.estimate(std::span<const double>(x, n));
    ++best.evaluations;
    if (std::isnan(v)) return maximize_ ? -HUGE_VAL : HUGE_VAL;
    if (std::isnan(best.value) || better(v, best.value)) {
      best.value = v;
      best.point.assign(x, x + n);
    }
    return v;
  }
  bool better(double a, double b) const { return maximize_ ? a > b : a < b; }
  bool maximizing() const { return maximize_; }
  const fbv::ConstantProblem& problem() const { return p_; }

 private:
  const fbv::ConstantProblem& p_;
  bool maximize_;
};

struct NloptContext {
  const Sampler* sampler;
  Best* best;
};

double nlopt_objective(unsigned, const double* x, double*, void* data) {
  auto* c = static_cast<NloptContext*>(data);
  return (*c->sampler)(x, *c->best);
}

// One Nelder-Mead run from x0 (NLopt's default initial simplex, bounded by the domain).
void nelder_mead(const Sampler& s, std::vector<double> x0, int max_evaluations, Best& best) {
  const auto& d = s.problem().domain;
  const unsigned n = static_cast<unsigned>(d.size());
  std::vector<double> lo(n), hi(n);
  for (unsigned i = 0; i < n; ++i) lo[i] = d[i].lower(), hi[i] = d[i].upper();
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, n);
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  NloptContext context{&s, &best};
  if (s.maximizing())
    nlopt_set_max_objective(opt, nlopt_objective, &context);
  else
    nlopt_set_min_objective(opt, nlopt_objective, &context);
  nlopt_set_xtol_rel(opt, 1e-10);
  nlopt_set_ftol_rel(opt, 1e-12);
  nlopt_set_maxeval(opt, max_evaluations);
  double f = 0;
  nlopt_optimize(opt, x0.data(), &f);  // the best point is tracked in `best`, whatever the outcome
  nlopt_destroy(opt);
}

std::vector<double> uniform_point(const fbv::bnb::Box& d, std::mt19937_64& rng) {
  std::vector<double> x(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    x[i] = std::uniform_real_distribution<double>(d[i].lower(), d[i].upper())(rng);
  return x;
}

Best single_start(const Sampler& s, int max_evaluations) {
  const auto& d = s.problem().domain;
  std::vector<double> x0(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) x0[i] = std::clamp(0.0, d[i].lower(), d[i].upper());
  Best best;
  const auto t = Clock::now();
  nelder_mead(s, x0, max_evaluations, best);
  best.seconds = since(t);
  return best;
}

Best multi_start(const Sampler& s, int starts, unsigned seed, int max_evaluations) {
  std::mt19937_64 rng(seed);
  Best best;
  const auto t = Clock::now();
  for (int k = 0; k < starts; ++k) nelder_mead(s, uniform_point(s.problem().domain, rng), max_evaluations, best);
  best.seconds = since(t);
  return best;
}

Best random_sampling(const Sampler& s, double seconds, unsigned seed) {
  std::mt19937_64 rng(seed);
  Best best;
  const auto t = Clock::now();
  do {
    for (int k = 0; k < 16; ++k) s(uniform_point(s.problem().domain, rng).data(), best);
  } while (since(t) < seconds);
  best.seconds = since(t);
  return best;
}

// How far a sampled value falls short of the certified bound on its side (relative): below the
// upper bound of a supremum, above the lower bound of an infimum. Negative: beyond the bound.
double shortfall(const fbv::CertifiedConstant& c, double v) {
  const double bound = c.sense() == fbv::Sense::kSupremum ? c.upper : c.lower;
  const double diff = c.sense() == fbv::Sense::kSupremum ? bound - v : v - bound;
  return bound == 0 ? diff : diff / std::fabs(bound);
}

// How far a value falls short of fbverify's attained side (the rigorous value at its witness:
// lower for a supremum, upper for an infimum). Positive: the exact constant is provably beyond v.
double below_attained(const fbv::CertifiedConstant& c, double v) {
  const double attained = c.sense() == fbv::Sense::kSupremum ? c.lower : c.upper;
  const double diff = c.sense() == fbv::Sense::kSupremum ? attained - v : v - attained;
  return attained == 0 ? diff : diff / std::fabs(attained);
}

std::string num(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string percent(double s) {
  if (std::isnan(s)) return "–";
  if (s != 0 && std::fabs(s) < 1e-6) return num("%.1e %%", 100 * s);
  return num("%.3g %%", 100 * s);
}

std::string value_cell(const Best& b) { return std::isnan(b.value) ? "none found" : num("%.7g", b.value); }

std::string point_text(const fbv::ConstantProblem& p, const std::vector<double>& x) {
  std::string s;
  for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + p.coordinates[i] + " = " + num("%.17g", x[i]);
  return s;
}

// A sampled point beyond the certified bound, with its rigorous re-evaluation.
struct Violation {
  std::string constant, method, point;
  double sampled;
  std::string rigorous;
};

void check(const fbv::CertifiedConstant& c, const fbv::ConstantProblem& p, const std::string& method, const Best& b,
           std::vector<Violation>& out) {
  if (std::isnan(b.value) || shortfall(c, b.value) >= 0) return;
  std::string rigorous = "no rigorous witness there";
  {
    fbv::RoundingScope rounding;
    const fbv::bnb::Witness w = p.objective->witness(b.point);
    if (w.valid) {
      const fbv::Interval lo = p.to_constant ? p.to_constant(w.value.lower()) : fbv::Interval(w.value.lower());
      const fbv::Interval hi = p.to_constant ? p.to_constant(w.value.upper()) : fbv::Interval(w.value.upper());
      const bool certain = c.sense() == fbv::Sense::kSupremum ? lo.lower() > c.upper : hi.upper() < c.lower;
      rigorous = "rigorous enclosure [" + num("%.17g", lo.lower()) + ", " + num("%.17g", hi.upper()) + "]" +
                 (certain ? ": CERTAINLY BEYOND THE BOUND" : ": overlaps the bound (rounding of the estimate)");
    }
  }
  out.push_back({c.name(), method, point_text(p, b.point), b.value, rigorous});
}

std::map<std::string, double> read_authors(const std::string& path) {
  std::map<std::string, double> values;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    if (comma == std::string::npos) continue;
    char* end = nullptr;
    const std::string number = line.substr(comma + 1);
    const double v = std::strtod(number.c_str(), &end);
    if (end != number.c_str()) values.emplace(line.substr(0, comma), v);
  }
  return values;
}

struct Computed {
  std::string label;  // the model file
  const fbv::RobotModel* robot;
  const fbv::ConstantsReport* report;
};

void authors_table(const std::vector<Computed>& ours, const std::string& path) {
  const auto theirs = read_authors(path);
  struct Row {
    const char* them;
    const char* ours;
    const char* remark;
  };
  const Row rows[] = {
      {"maxEigH", "lambda_max_H", ""},
      {"minEigH", "lambda_min_H", ""},
      {"maxG", "max_norm_g", "ours: of the effective g (the preload removes the weight along z)"},
      {"kG", "k_g", "theirs: n max|entry| (66), ours: the spectral norm"},
      {"kC", "k_C", ""},
      {"kK", "k_K", "ours with the n_p factor of (27)"},
      {"kB", "k_B", "ours with the n_p factor of (28)"},
      {"kX", "k_x", ""},
      {"minEigK_p_eq", "min_lambda_min_K_s", "over ||x_p|| <= k_x"},
      {"minEigB_p_eq", "min_lambda_min_B_s", "over ||x_p|| <= k_x"},
      {"maxEigK", "max_lambda_max_K_s", ""},
      {"maxEigB", "max_lambda_max_B_s", ""},
      {"k", "k", "k = k_g + k_K k_x (42), interval arithmetic on the three enclosures"},
      {"total_mass", "total_mass", "from the URDF"},
  };
  std::printf("\n#### The original authors' rover constants next to ours\n\n");
  std::printf("Theirs: `%s`. \"inside\": their value lies in our certified enclosure.\n\n", path.c_str());
  std::printf("| theirs | their value | ours |");
  for (const auto& m : ours) std::printf(" fbverify, `%s` | theirs vs it |", m.label.c_str());
  std::printf(" remark |\n|---|---|---|");
  for (std::size_t i = 0; i < ours.size(); ++i) std::printf("---|---|");
  std::printf("---|\n");
  auto cell = [](const fbv::Interval& v) {
    std::string s = "[" + num("%.7g", v.lower()) + ", " + num("%.7g", v.upper()) + "]";
    return s;
  };
  auto compare = [](double v, const fbv::Interval& e) {
    if (v < e.lower()) return "below by " + percent((e.lower() - v) / std::fabs(e.lower()));
    if (v > e.upper()) return "above by " + percent((v - e.upper()) / std::fabs(e.upper()));
    return std::string("inside");
  };
  fbv::RoundingScope rounding;
  auto enclosure = [](const fbv::CertifiedConstant& c) {
    return fbv::Interval(c.lower, c.upper);
  };
  for (const Row& row : rows) {
    const auto t = theirs.find(row.them);
    if (t == theirs.end()) continue;
    std::printf("| %s | %.7g | %s |", row.them, t->second, row.ours);
    for (const auto& m : ours) {
      const std::string name = row.ours;
      std::optional<fbv::Interval> e;
      if (name == "total_mass") {
        e = m.robot->total_mass;
      } else if (name == "k") {
        using enum fbv::ConstantId;
        e = fbv::k_of_gravity_and_springs(enclosure(m.report->get(kKg)), enclosure(m.report->get(kKK)),
                                          enclosure(m.report->get(kKx)));
      } else if (const fbv::CertifiedConstant* c = m.report->find(*fbv::constant_id_of(name))) {
        e = enclosure(*c);
      }
      if (e)
        std::printf(" %s | %s |", cell(*e).c_str(), compare(t->second, *e).c_str());
      else
        std::printf(" – | – |");
    }
    std::printf(" %s |\n", row.remark);
  }
}

Options parse(int argc, char** argv) {
  Options o;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: bench_sampling MODEL [--time-limit S] [--gap G] [--starts N] [--seed S] [--threads T] "
                 "[--authors CSV [--authors-model MODEL]...]\n");
    std::exit(3);
  }
  o.model = argv[1];
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const char* v = argv[i + 1];
    if (k == "--time-limit") o.time_limit = std::atof(v);
    else if (k == "--gap") o.gap = std::atof(v);
    else if (k == "--starts") o.starts = std::atoi(v);
    else if (k == "--seed") o.seed = static_cast<unsigned>(std::strtoul(v, nullptr, 10));
    else if (k == "--threads") o.threads = std::atoi(v);
    else if (k == "--authors") o.authors = v;
    else if (k == "--authors-model") o.authors_models.push_back(v);
    else {
      std::fprintf(stderr, "bench_sampling: unknown option %s\n", k.c_str());
      std::exit(3);
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const fbv::RobotModel robot = fbv::load_robot_model(o.model);

  fbv::ConstantsOptions co;
  co.relative_gap = o.gap;
  co.time_limit_seconds = o.time_limit;
  co.threads = o.threads;
  const fbv::ConstantsReport report = fbv::compute_constants(robot, co);
  const double k_x_radius = robot.n_passive > 0 ? report.get(fbv::ConstantId::kKx).upper : 0;

  std::printf("### %s (`%s`, %d coordinates: %d passive, %d active)\n\n", robot.name.c_str(), o.model.c_str(), robot.nq(),
              robot.n_passive, robot.n_active);
  std::printf("| constant | sense | fbverify [lower, upper] | s | NM-single | shortfall | NM-multi (%d starts) | shortfall | s "
              "| random (same time as fbverify) | samples | shortfall | NM-single short of fbverify's attained value |\n",
              o.starts);
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Violation> violations;
  for (const auto& c : report.constants) {
    const fbv::ConstantProblem p = fbv::constant_problem(robot, c.id, k_x_radius);
    const Sampler s(p);
    const Best single = single_start(s, o.max_evaluations);
    const Best multi = multi_start(s, o.starts, o.seed, o.max_evaluations);
    const Best random = random_sampling(s, c.seconds, o.seed + 1);
    check(c, p, "NM-single", single, violations);
    check(c, p, "NM-multi", multi, violations);
    check(c, p, "random", random, violations);
    const bool budget = c.status == fbv::bnb::Status::kBudgetExhausted;
    std::printf("| %s%s | %s | [%.7g, %.7g]%s | %.2f%s | %s | %s | %s | %s | %.2f (%ld evals) | %s | %ld | %s | %s |\n", c.name(),
                c.valid ? "" : " (NOT PROVEN)", c.sense() == fbv::Sense::kSupremum ? "sup" : "inf", c.lower, c.upper,
                budget ? num(" (gap %.1e)", c.relative_gap()).c_str() : "", c.seconds, budget ? " (limit)" : "",
                value_cell(single).c_str(), percent(shortfall(c, single.value)).c_str(), value_cell(multi).c_str(),
                percent(shortfall(c, multi.value)).c_str(), multi.seconds, multi.evaluations, value_cell(random).c_str(),
                random.evaluations, percent(shortfall(c, random.value)).c_str(),
                percent(below_attained(c, single.value)).c_str());
    std::fflush(stdout);
  }
  std::printf("\n");
  if (violations.empty()) {
    std::printf("No sampled value lies beyond fbverify's certified bound.\n");
  } else {
    std::printf("**SAMPLED VALUES BEYOND THE CERTIFIED BOUND (a soundness bug if the rigorous enclosure confirms it):**\n\n");
    for (const auto& v : violations)
      std::printf("- **%s**, %s: %.17g at (%s); %s\n", v.constant.c_str(), v.method.c_str(), v.sampled, v.point.c_str(),
                  v.rigorous.c_str());
  }
  if (!o.authors.empty()) {
    // Further models (e.g. the authors' own configuration): fbverify only, same options.
    std::vector<fbv::RobotModel> robots;
    std::vector<fbv::ConstantsReport> reports;
    robots.reserve(o.authors_models.size());
    reports.reserve(o.authors_models.size());
    for (const auto& m : o.authors_models) {
      robots.push_back(fbv::load_robot_model(m));
      reports.push_back(fbv::compute_constants(robots.back(), co));
    }
    std::vector<Computed> computed{{o.model, &robot, &report}};
    for (std::size_t i = 0; i < robots.size(); ++i) computed.push_back({o.authors_models[i], &robots[i], &reports[i]});
    authors_table(computed, o.authors);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      std::printf("\nfbverify on `%s`, for the table above:", o.authors_models[i].c_str());
      for (const auto& c : reports[i].constants)
        std::printf(" %s %.2f s%s%s;", c.name(), c.seconds,
                    c.status == fbv::bnb::Status::kBudgetExhausted ? num(" (limit, gap %.1e)", c.relative_gap()).c_str() : "",
                    c.valid ? "" : " NOT PROVEN");
      std::printf("\n");
    }
  }
  return violations.empty() ? 0 : 1;
}
