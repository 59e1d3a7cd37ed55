// Soundness of the certified constants against an independent search in double.
//
// For every constant of the planar model and of the rover, the certified enclosure is computed
// with a small budget (relative gap 1e-2, a time limit of a few seconds: the enclosure must be
// valid even when the budget runs out), then the quantity is written again here from its
// definition (docs/method.md, "Constants") and searched by >= 1e5 uniform random samples of its
// domain followed by a compass search from the best samples. The checks:
//   * soundness: the best sampled value lies inside the enclosure's proven side
//     (<= upper for a supremum, >= lower for an infimum), up to 1e-9 relative for the double
//     evaluation;
//   * the witness reproduces the attained side: the quantity evaluated in double at the witness
//     is on the correct side of it (>= lower for a supremum, <= upper for an infimum, up to the
//     same 1e-9) and within 1e-6 relative of it (k_x: 1e-5, the witness value is the lower end
//     of a Krawczyk box of relative radius up to 1e-6 per coordinate).
// The shortfall (certified upper - best sampled for a supremum, best sampled - certified lower
// for an infimum) is printed ("[ shortfall ]" lines) and recorded as a test property: it bounds
// how much the enclosure could still be tightened.
//
// Also:
//   * InclusionFunctionsOnSmallBoxes: each constant's objective (constant_problem()) on small
//     random boxes must enclose the double values at points of the box (a loose global bound
//     under a small budget would hide a wrong inclusion function);
//   * min_lambda_min_*: the attained side (upper) is the value at the witness, which lies in
//     the ball ||x_p|| <= k_x.lower; with an unproven k_x (lower = -inf) the ball is {0}.
//     Both failed before the fix in src/problems/suspension_constants.cpp (upper was the
//     smaller of the two searches' witness values, one of them from the ball of k_x.upper);
//   * EvalReproducesLambdaMaxHWitness: `fbverify eval --json` at the witness of lambda_max_H
//     gives back the certified lower bound from the H it prints.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fbv/constants/constants.hpp"
#include "fbv/core/dual.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/derivatives.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/dynamics/mass_matrix_derivatives.hpp"
#include "fbv/dynamics/rnea.hpp"
#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kSamples = 100'000;
constexpr double kDoubleTolerance = 1e-9;   // relative, for the double evaluation only
constexpr double kWitnessTolerance = 1e-6;  // relative, witness value vs attained side

std::filesystem::path source_dir() {
  if (const char* dir = std::getenv("FBV_SOURCE_DIR")) return dir;
  return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
}

// A shipped model and its midpoint (double) rigid-body model.
struct Loaded {
  std::string label;
  RobotModel robot;
  ModelTpl<double> point;
};

Loaded load(const std::string& label, const std::string& relative) {
  Loaded m{label, load_robot_model(source_dir() / "models" / relative), {}};
  m.point = m.robot.rigid.cast<double>();
  return m;
}

const Loaded& planar() {
  static const Loaded m = load("planar", "planar/model.yaml");
  return m;
}
const Loaded& rover() {
  static const Loaded m = load("rover", "rover/model.yaml");
  return m;
}
const Loaded& jaco_on_rover() {
  static const Loaded m = load("jaco-on-rover", "jaco-on-rover/model.yaml");
  return m;
}
const Loaded& rover_small() {
  static const Loaded m = load("rover-small-passive", "rover/model-small-passive.yaml");
  return m;
}

ConstantsOptions budget(double seconds) {
  ConstantsOptions o;
  o.relative_gap = 1e-2;
  o.time_limit_seconds = seconds;
  return o;
}

// ----------------------------------------------------------------------------------------
// Boxes and the search in double
// ----------------------------------------------------------------------------------------

struct Box {
  Eigen::VectorXd lo, hi;
  int size() const { return static_cast<int>(lo.size()); }
};

Box domain_of(const RobotModel& robot, bool passive_only) {
  const int n = passive_only ? robot.n_passive : robot.nq();
  Box b{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    b.lo[i] = robot.coordinates[i].range.lower();
    b.hi[i] = robot.coordinates[i].range.upper();
  }
  return b;
}

bool inside(const Box& b, const Eigen::VectorXd& x) {
  for (int i = 0; i < b.size(); ++i)
    if (!(b.lo[i] <= x[i] && x[i] <= b.hi[i])) return false;
  return true;
}

using Quantity = std::function<double(const Eigen::VectorXd&)>;  // NaN: infeasible point

struct Extreme {
  double value = kNaN;
  Eigen::VectorXd at;
  std::size_t samples = 0;  // feasible samples evaluated
};

// sign = +1: a supremum is sought, -1: an infimum.
bool better(double a, double b, double sign) { return std::isfinite(a) && (!std::isfinite(b) || sign * a > sign * b); }

// Compass search on sign * f inside the box, from x: steps from 5% of each side, halved down
// to 1e-10 of it.
Eigen::VectorXd compass_search(const Quantity& f, Eigen::VectorXd x, const Box& box, double sign,
                               int max_evaluations = 3000) {
  const int n = box.size();
  Eigen::VectorXd step = 0.05 * (box.hi - box.lo);
  double fx = f(x);
  int evaluations = 1;
  while (evaluations < max_evaluations) {
    bool improved = false;
    for (int i = 0; i < n; ++i)
      for (double s : {1.0, -1.0}) {
        Eigen::VectorXd y = x;
        y[i] = std::clamp(x[i] + s * step[i], box.lo[i], box.hi[i]);
        const double fy = f(y);
        ++evaluations;
        if (better(fy, fx, sign)) {
          x = y, fx = fy, improved = true;
          break;
        }
      }
    if (!improved) {
      step *= 0.5;
      if ((step.array() / (box.hi - box.lo).array().max(1e-300)).maxCoeff() < 1e-10) break;
    }
  }
  return x;
}

// >= `samples` feasible uniform samples of the box (infeasible ones are drawn again), then a
// compass search from each of the `refine` best ones.
Extreme search(const Quantity& f, const Box& box, double sign, std::uint64_t seed,
               std::size_t samples = kSamples, int refine = 8) {
  std::mt19937_64 rng(seed);
  std::vector<std::uniform_real_distribution<double>> coordinate;
  for (int i = 0; i < box.size(); ++i) coordinate.emplace_back(box.lo[i], box.hi[i]);
  std::vector<std::pair<double, Eigen::VectorXd>> best;  // the `refine` best, unordered
  Extreme e;
  Eigen::VectorXd x(box.size());
  for (std::size_t drawn = 0; e.samples < samples && drawn < 50 * samples; ++drawn) {
    for (int i = 0; i < box.size(); ++i) x[i] = coordinate[i](rng);
    const double v = f(x);
    if (!std::isfinite(v)) continue;
    ++e.samples;
    if (static_cast<int>(best.size()) < refine) {
      best.emplace_back(v, x);
    } else {
      auto worst = std::min_element(best.begin(), best.end(),
                                    [sign](const auto& a, const auto& b) { return sign * a.first < sign * b.first; });
      if (sign * v > sign * worst->first) *worst = {v, x};
    }
  }
  for (const auto& [v, start] : best) {
    if (better(v, e.value, sign)) e.value = v, e.at = start;
    const Eigen::VectorXd y = compass_search(f, start, box, sign);
    if (const double fy = f(y); better(fy, e.value, sign)) e.value = fy, e.at = y;
  }
  return e;
}

Eigen::VectorXd witness_of(const CertifiedConstant& c, const RobotModel& robot) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(c.witness.size()));
  for (std::size_t i = 0; i < c.witness.size(); ++i) {
    EXPECT_EQ(c.witness[i].first, robot.coordinates[i].name) << c.name() << ": witness coordinate " << i;
    w[static_cast<Eigen::Index>(i)] = c.witness[i].second;
  }
  return w;
}

double relative(double a, double b) {
  const double scale = std::max(std::fabs(a), std::fabs(b));
  return scale == 0 ? 0.0 : std::fabs(a - b) / scale;
}

// ----------------------------------------------------------------------------------------
// The checks and the shortfall report
// ----------------------------------------------------------------------------------------

void report(const std::string& model, const CertifiedConstant& c, const Extreme& e, double at_witness) {
  const bool sup = c.sense() == Sense::kSupremum;
  const double bound = sup ? c.upper : c.lower;
  const double shortfall = sup ? c.upper - e.value : e.value - c.lower;
  const double rel_shortfall = shortfall / std::max({std::fabs(bound), std::fabs(e.value), 1e-300});
  std::cout << fmt::format(
      "[ shortfall ] {:<20} {:<19} {} [{:.10g}, {:.10g}] {:<16} {:.1f} s; best sampled {:.10g} ({} samples) "
      "shortfall {:.3e} (rel {:.3e}); at witness {:.10g}\n",
      model, c.name(), sup ? "sup" : "inf", c.lower, c.upper, bnb::to_string(c.status), c.seconds, e.value, e.samples,
      shortfall, rel_shortfall, at_witness);
  ::testing::Test::RecordProperty(model + "." + c.name() + ".shortfall", fmt::format("{:.6e}", shortfall));
  ::testing::Test::RecordProperty(model + "." + c.name() + ".relative_shortfall", fmt::format("{:.6e}", rel_shortfall));
}

// `at_witness`: the quantity in double at c's witness; `witness_tolerance`: how far (relative)
// it may lie from the attained side; `scale`: the magnitude the double evaluation's rounding
// error is relative to when it exceeds the value's own (an eigenvalue near 0 of a matrix of
// norm `scale` is computed to about 1e-16 * scale).
void check(const std::string& model, const CertifiedConstant& c, const Extreme& e, double at_witness,
           double witness_tolerance = kWitnessTolerance, double scale = 0, std::size_t min_samples = kSamples) {
  report(model, c, e, at_witness);
  ASSERT_TRUE(std::isfinite(e.value)) << c.name() << ": no feasible sample";
  EXPECT_GE(e.samples, min_samples) << c.name();
  EXPECT_LE(c.lower, c.upper) << c.name();
  EXPECT_TRUE(std::isfinite(c.lower) && std::isfinite(c.upper)) << c.name() << " [" << c.lower << ", " << c.upper << "]";
  const auto tol = [scale](double a, double b) { return kDoubleTolerance * std::max({std::fabs(a), std::fabs(b), scale}); };
  const double side = c.sense() == Sense::kSupremum ? c.lower : c.upper;
  const double closeness = witness_tolerance * std::max(std::fabs(at_witness), std::fabs(side)) + tol(at_witness, side);
  if (c.sense() == Sense::kSupremum) {
    EXPECT_LE(e.value, c.upper + tol(e.value, c.upper))
        << "SOUNDNESS: " << model << " " << c.name() << " = " << e.value << " sampled above the certified upper bound "
        << c.upper << " (by " << e.value - c.upper << ")";
    EXPECT_GE(at_witness, c.lower - tol(at_witness, c.lower))
        << model << " " << c.name() << ": the witness value is below the certified lower bound";
  } else {
    EXPECT_GE(e.value, c.lower - tol(e.value, c.lower))
        << "SOUNDNESS: " << model << " " << c.name() << " = " << e.value << " sampled below the certified lower bound "
        << c.lower << " (by " << c.lower - e.value << ")";
    EXPECT_LE(at_witness, c.upper + tol(at_witness, c.upper))
        << model << " " << c.name() << ": the witness value is above the certified upper bound (the attained side)";
  }
  EXPECT_LE(std::fabs(at_witness - side), closeness)
      << model << " " << c.name() << ": witness value " << fmt::format("{:.17g}", at_witness) << " vs attained side "
      << fmt::format("{:.17g}", side);
}

// ----------------------------------------------------------------------------------------
// The quantities, written from their definitions
// ----------------------------------------------------------------------------------------

Eigen::VectorXd eigenvalues_of_symmetric_part(const Eigen::MatrixXd& m) {
  const Eigen::MatrixXd s = 0.5 * (m + m.transpose());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s, Eigen::EigenvaluesOnly).eigenvalues();
}

Eigen::MatrixXd mass_matrix_at(const Loaded& m, const Eigen::VectorXd& x) {
  const VectorX<double> q = x;
  return mass_matrix_of<double>(m.point, q);
}

// Small fixed-capacity vectors and matrices: the k_C search runs millions of n x n products.
using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;
using SmallMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;
using Gamma = std::vector<SmallMat>;

// ||Gamma[v, v]|| = ||C(x, v) v|| for Christoffel matrices Gamma_i.
double gamma_vv(const Gamma& gamma, const SmallVec& v) {
  double s = 0;
  for (const auto& g : gamma) {
    const double q = v.dot(g * v);
    s += q * q;
  }
  return std::sqrt(s);
}

// Tensor power iteration v <- normalize(sum_i (v^T G_i v) G_i v): a fixed point is a critical
// point of ||Gamma[v, v]||^2 on the unit sphere.
SmallVec power_iterate(const Gamma& gamma, SmallVec v, int iterations) {
  v.normalize();
  for (int it = 0; it < iterations; ++it) {
    SmallVec next = SmallVec::Zero(v.size());
    for (const auto& g : gamma) {
      const SmallVec gv = g * v;
      next += v.dot(gv) * gv;
    }
    if (!(next.norm() > 0)) break;
    next.normalize();
    if (gamma_vv(gamma, next) < gamma_vv(gamma, v)) break;
    v = next;
  }
  return v;
}

// sup over unit v of ||Gamma[v, v]||: power iteration from the starts (the best v is stored).
double sup_over_directions(const Gamma& gamma, const std::vector<SmallVec>& starts,
                           int iterations, SmallVec* best_v = nullptr) {
  double best = -1;
  for (const auto& s : starts) {
    const SmallVec v = power_iterate(gamma, s, iterations);
    if (const double f = gamma_vv(gamma, v); f > best) {
      best = f;
      if (best_v) *best_v = v;
    }
  }
  return best;
}

std::vector<SmallVec> random_unit_vectors(int n, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<SmallVec> out;
  for (int c = 0; c < count; ++c) {
    SmallVec v(n);
    for (int i = 0; i < n; ++i) v[i] = normal(rng);
    out.push_back(v.normalized());
  }
  return out;
}

// Gamma at x from the CRBA derivatives (fast; used for the sampling).
template <int N>
Gamma christoffel_from_crba_n(const Loaded& m, const SmallVec& x) {
  const VectorX<double> q = x;
  const auto gamma = christoffel_symbols(mass_matrix_derivatives<N>(m.point, q));
  return {gamma.begin(), gamma.end()};
}
Gamma christoffel_from_crba(const Loaded& m, const SmallVec& x) {
  switch (x.size()) {  // fixed-size duals where the shipped models need them: much faster
    case 4: return christoffel_from_crba_n<4>(m, x);
    case 6: return christoffel_from_crba_n<6>(m, x);
    default: return christoffel_from_crba_n<Eigen::Dynamic>(m, x);
  }
}

// dg/dx by forward differentiation of gravity_vector, in double: independent of the closed
// form that the search uses.
template <int N>
Eigen::MatrixXd gravity_jacobian_by_duals(const Loaded& m, const Eigen::VectorXd& x) {
  DataTpl<Dual<double, N>> data(m.point);
  const VectorX<Dual<double, N>>& g = gravity_vector(m.point, data, seed_variables<N>(VectorX<double>(x)));
  Eigen::MatrixXd jacobian(x.size(), x.size());
  for (int i = 0; i < x.size(); ++i)
    for (int k = 0; k < x.size(); ++k) jacobian(i, k) = partial_derivative(g[i], k);
  return jacobian;
}

Eigen::MatrixXd gravity_jacobian_at(const Loaded& m, const Eigen::VectorXd& x) {
  switch (x.size()) {
    case 4: return gravity_jacobian_by_duals<4>(m, x);
    case 6: return gravity_jacobian_by_duals<6>(m, x);
    default: return gravity_jacobian_by_duals<Eigen::Dynamic>(m, x);
  }
}

// Gamma at x from C(x, v) v of the RNEA alone (polarisation of the quadratic form v -> C(x,v)v):
// an evaluation independent of the CRBA derivatives, used at the best points and the witness.
Gamma christoffel_from_rnea(const Loaded& m, const SmallVec& x) {
  const int n = m.robot.nq();
  DataTpl<double> data(m.point);
  const VectorX<double> q = x;
  auto cqd = [&](const SmallVec& v) -> SmallVec {
    const VectorX<double> qd = v;
    return coriolis_times_velocity(m.point, data, q, qd);
  };
  Gamma gamma(n, SmallMat(n, n));
  for (int j = 0; j < n; ++j) {
    const SmallVec c = cqd(SmallVec::Unit(n, j));
    for (int i = 0; i < n; ++i) gamma[i](j, j) = c[i];
    for (int k = j + 1; k < n; ++k) {
      const SmallVec plus = cqd(SmallVec::Unit(n, j) + SmallVec::Unit(n, k));
      const SmallVec minus = cqd(SmallVec::Unit(n, j) - SmallVec::Unit(n, k));
      for (int i = 0; i < n; ++i) gamma[i](j, k) = gamma[i](k, j) = 0.25 * (plus[i] - minus[i]);
    }
  }
  return gamma;
}

// A thorough sup over unit v at one x: many random directions, the eigenvectors of each
// Gamma_i, then power iteration from the best of them.
double thorough_k_c_at(const Gamma& gamma, SmallVec* best_v = nullptr) {
  const int n = static_cast<int>(gamma.size());
  std::vector<SmallVec> starts = random_unit_vectors(n, 20000, 7);
  for (const auto& g : gamma) {
    const Eigen::SelfAdjointEigenSolver<SmallMat> es(0.5 * (g + g.transpose()));
    for (int k = 0; k < n; ++k) starts.push_back(es.eigenvectors().col(k));
  }
  std::vector<std::pair<double, int>> ranked;
  for (int i = 0; i < static_cast<int>(starts.size()); ++i) ranked.emplace_back(-gamma_vv(gamma, starts[i]), i);
  const std::size_t keep = std::min<std::size_t>(ranked.size(), 100);
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(keep), ranked.end());
  std::vector<SmallVec> best_starts;
  for (std::size_t i = 0; i < keep; ++i) best_starts.push_back(starts[ranked[i].second]);
  starts = std::move(best_starts);
  return sup_over_directions(gamma, starts, 500, best_v);
}

// dM/dx_k, k < n_p, of a suspension matrix (the symmetric part for the damping: k_B bounds (38),
// which sees only that), by central differences of a double evaluation: independent of the
// duals the search differentiates with. Step h = 1e-5 of the side: an error ~ h^2 times the
// third derivative, far below the tolerance (point_quantity's scale).
std::vector<Eigen::MatrixXd> suspension_slopes(const RobotModel& robot, bool stiffness, const Eigen::VectorXd& xp) {
  const int n = robot.n_passive;
  std::vector<Eigen::MatrixXd> a;
  for (int k = 0; k < n; ++k) {
    const double h = 1e-5 * robot.coordinates[k].range.width();
    Eigen::VectorXd up = xp, down = xp;
    up[k] += h, down[k] -= h;
    const VectorX<double> u = up, d = down;
    Eigen::MatrixXd slope = stiffness ? Eigen::MatrixXd(suspension_stiffness<double>(robot, u) - suspension_stiffness<double>(robot, d))
                                      : Eigen::MatrixXd(suspension_damping<double>(robot, u) - suspension_damping<double>(robot, d));
    slope /= 2 * h;
    if (!stiffness) slope = Eigen::MatrixXd(0.5 * (slope + slope.transpose()));
    a.push_back(slope);
  }
  return a;
}

double spectral_norm(const Eigen::MatrixXd& m) { return Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues()[0]; }

Eigen::MatrixXd along(const std::vector<Eigen::MatrixXd>& a, const Eigen::VectorXd& v) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(a[0].rows(), a[0].cols());
  for (std::size_t k = 0; k < a.size(); ++k) m += v[static_cast<Eigen::Index>(k)] * a[k];
  return m;
}

// sup over unit v of ||sum_k v_k A_k||_2, the tensor's spectral norm, by alternating
// maximisation (v -> the top singular pair (u, w) of sum_k v_k A_k -> v = (u^T A_k w)_k
// normalised, which never decreases the norm) from the unit vectors and 8 random starts, each
// until it stops improving.
double derivative_norm(const std::vector<Eigen::MatrixXd>& a) {
  const int n = static_cast<int>(a.size());
  std::vector<SmallVec> starts = random_unit_vectors(n, 8, 17);
  for (int k = 0; k < n; ++k) starts.push_back(SmallVec::Unit(n, k));
  double best = 0;
  for (SmallVec v : starts) {
    double norm = spectral_norm(along(a, v));
    for (int it = 0; it < 100; ++it) {
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(along(a, v), Eigen::ComputeFullU | Eigen::ComputeFullV);
      SmallVec c(n);
      for (int k = 0; k < n; ++k) c[k] = svd.matrixU().col(0).dot(a[k] * svd.matrixV().col(0));
      if (c.norm() == 0) break;
      v = c / c.norm();
      const double next = spectral_norm(along(a, v));
      const bool stalled = next <= norm * (1 + 1e-13);
      norm = std::fmax(norm, next);
      if (stalled) break;
    }
    best = std::fmax(best, norm);
  }
  return best;
}

// The half-sphere direction of the k_K, k_B problems' angle coordinates, written out per n_p.
Eigen::VectorXd direction_of(const Eigen::VectorXd& angles, int n) {
  Eigen::VectorXd v(n);
  if (n == 1) v << 1.0;
  if (n == 2) v << std::cos(angles[0]), std::sin(angles[0]);
  if (n == 3) v << std::cos(angles[0]), std::sin(angles[0]) * std::cos(angles[1]), std::sin(angles[0]) * std::sin(angles[1]);
  EXPECT_LE(n, 3) << "direction_of: write out the direction for n_p > 3";
  return v;
}

Eigen::MatrixXd suspension_at(const RobotModel& robot, bool stiffness, const Eigen::VectorXd& xp) {
  const VectorX<double> x = xp;
  return stiffness ? suspension_stiffness<double>(robot, x) : suspension_damping<double>(robot, x);
}

// ----------------------------------------------------------------------------------------
// Equilibria (k_x): r(x_p) = g_p,eff(x_p, x_a) + K_s(x_p) x_p = 0 (32)
// ----------------------------------------------------------------------------------------

// g is taken from the inverse dynamics at rest (tau = RNEA(x, 0, 0) = g(x)), not from
// gravity_vector, and the preload's constant weight terms are removed as the model declares.
class EquilibriumSolver {
 public:
  explicit EquilibriumSolver(const Loaded& m)
      : m_(m), np_(m.robot.n_passive), n_(m.robot.nq()), data_(m.point), passive_(domain_of(m.robot, true)) {}

  struct Residual {
    Eigen::VectorXd r;
    double scale = 0;  // magnitude of the terms, for the convergence test
  };

  Residual residual(const Eigen::VectorXd& x) {
    const VectorX<double> q = x, zero = VectorX<double>::Zero(n_);
    Eigen::VectorXd g = rnea(m_.point, data_, q, zero, zero);
    for (std::size_t k = 0; k < m_.robot.weight_cancelled.size(); ++k)
      g[m_.robot.weight_cancelled[k]] -= m_.robot.cancelled_weight[k].midpoint();
    const Eigen::VectorXd xp = x.head(np_);
    const Eigen::VectorXd spring = suspension_at(m_.robot, true, xp) * xp;
    Residual res{g.head(np_) + spring, 0.0};
    res.scale = g.head(np_).cwiseAbs().sum() + spring.cwiseAbs().sum();
    return res;
  }

  // dr/dx_p: the spring term by forward differentiation (one pass over the expressions), the
  // gravity term by central differences of the RNEA.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& x) {
    Eigen::MatrixXd j = np_ == 2 ? spring_jacobian<2>(x) : np_ == 3 ? spring_jacobian<3>(x) : spring_jacobian<Eigen::Dynamic>(x);
    const VectorX<double> zero = VectorX<double>::Zero(n_);
    for (int k = 0; k < np_; ++k) {
      const double h = 1e-6 * (1.0 + std::fabs(x[k]));
      VectorX<double> plus = x, minus = x;
      plus[k] += h, minus[k] -= h;
      const Eigen::VectorXd gp = rnea(m_.point, data_, plus, zero, zero).head(np_);
      const Eigen::VectorXd gm = rnea(m_.point, data_, minus, zero, zero).head(np_);
      j.col(k) += (gp - gm) / (2 * h);
    }
    return j;
  }

  // Damped Newton in x_p with x_a fixed, from x's x_p. Returns the converged state if its x_p
  // lies in the passive domain.
  std::optional<Eigen::VectorXd> solve(Eigen::VectorXd x, int max_iterations = 30) {
    Residual res = residual(x);
    for (int it = 0; it < max_iterations && !converged(res, 1e-12); ++it) {
      const Eigen::VectorXd step = jacobian(x).colPivHouseholderQr().solve(res.r);
      if (!step.allFinite()) return std::nullopt;
      double t = 1.0;
      bool moved = false;
      for (int back = 0; back < 10 && !moved; ++back, t *= 0.5) {
        Eigen::VectorXd y = x;
        y.head(np_) -= t * step;
        if (!y.allFinite() || y.head(np_).cwiseAbs().maxCoeff() > 10.0) continue;
        const Residual ry = residual(y);
        if (ry.r.norm() < res.r.norm()) x = y, res = ry, moved = true;
      }
      if (!moved) break;
    }
    if (!converged(res, 1e-9) || !inside(passive_, x.head(np_))) return std::nullopt;
    return x;
  }

 private:
  template <int N>  // fixed N: no copies of a 16-entry gradient per operation
  Eigen::MatrixXd spring_jacobian(const Eigen::VectorXd& x) const {
    using D = Dual<double, N>;
    VectorX<D> xp(np_);
    for (int i = 0; i < np_; ++i) xp[i] = D::variable(x[i], i, np_);
    const VectorX<D> spring = suspension_stiffness<D>(m_.robot, xp) * xp;
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(np_, np_);
    for (int i = 0; i < np_; ++i)
      for (int k = 0; k < np_ && !spring[i].is_constant(); ++k) j(i, k) = spring[i].gradient()[k];
    return j;
  }

  static bool converged(const Residual& r, double tolerance) { return r.r.norm() <= tolerance * (1.0 + r.scale); }

  const Loaded& m_;
  int np_, n_;
  DataTpl<double> data_;
  Box passive_;
};

// ----------------------------------------------------------------------------------------
// The tests
// ----------------------------------------------------------------------------------------

const Loaded& model(const std::string& label) { return label == "planar" ? planar() : rover(); }

// One instance per shipped model (planar, rover), so that ctest can run them in parallel.
class ConstantsSoundness : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(Models, ConstantsSoundness, ::testing::Values("planar", "rover"),
                         [](const auto& info) { return info.param; });

double seconds_for(const Loaded& m, double planar_seconds, double rover_seconds) {
  return m.robot.nq() <= 4 ? planar_seconds : rover_seconds;
}

// A full-domain constant of a matrix or vector function: the common skeleton.
void check_full_domain(const Loaded& m, const CertifiedConstant& c, const Quantity& f, std::uint64_t seed) {
  const Box d = domain_of(m.robot, false);
  const double sign = c.sense() == Sense::kSupremum ? 1.0 : -1.0;
  const Extreme e = search(f, d, sign, seed);
  const Eigen::VectorXd w = witness_of(c, m.robot);
  ASSERT_EQ(w.size(), d.size()) << c.name();
  EXPECT_TRUE(inside(d, w)) << c.name() << ": witness outside the domain";
  EXPECT_TRUE(c.valid) << c.name() << ": " << c.note;
  check(m.label, c, e, f(w));
}

TEST_P(ConstantsSoundness, MassMatrixEigenvalues) {
  const Loaded* m = &model(GetParam());
  const ConstantsOptions o = budget(seconds_for(*m, 2, 3));
  const CertifiedConstant hi = certify_constant(m->robot, ConstantId::kLambdaMaxH, o);
  check_full_domain(*m, hi, [m](const Eigen::VectorXd& x) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(mass_matrix_at(*m, x), Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  }, 11);
  const CertifiedConstant lo = certify_constant(m->robot, ConstantId::kLambdaMinH, o);
  check_full_domain(*m, lo, [m](const Eigen::VectorXd& x) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(mass_matrix_at(*m, x), Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
  }, 12);
}

TEST_P(ConstantsSoundness, GravityNorm) {
  const Loaded* m = &model(GetParam());
  const CertifiedConstant c = certify_constant(m->robot, ConstantId::kMaxNormG, budget(seconds_for(*m, 2, 3)));
  check_full_domain(*m, c, [m](const Eigen::VectorXd& x) {
    const VectorX<double> q = x;
    return effective_gravity<double>(m->robot, m->point, q).norm();
  }, 21);
}

TEST_P(ConstantsSoundness, GravityJacobianNorm) {
  const Loaded* m = &model(GetParam());
  const CertifiedConstant c = certify_constant(m->robot, ConstantId::kKg, budget(2));
  // The spectral norm of dg/dx as computed (no symmetrisation): its largest singular value.
  check_full_domain(*m, c, [m](const Eigen::VectorXd& x) {
    return Eigen::JacobiSVD<Eigen::MatrixXd>(gravity_jacobian_at(*m, x)).singularValues()[0];
  }, 31);
}

TEST_P(ConstantsSoundness, Coriolis) {
  const Loaded* m = &model(GetParam());
  const int n = m->robot.nq();
  const CertifiedConstant c = certify_constant(m->robot, ConstantId::kKC, budget(2));
  // Sampling: Gamma from the CRBA derivatives, a few power-iteration starts per point (and
  // the best direction so far), so that 1e5 points stay cheap.
  const std::vector<SmallVec> fixed_starts = random_unit_vectors(n, 3, 41);
  SmallVec last_best = SmallVec::Unit(n, 0);
  const Quantity quick = [&](const Eigen::VectorXd& x) {
    const auto gamma = christoffel_from_crba(*m, x);
    std::vector<SmallVec> starts = fixed_starts;
    starts.push_back(last_best);
    SmallVec v;
    const double f = sup_over_directions(gamma, starts, 12, &v);
    last_best = v;
    return f;
  };
  const Box d = domain_of(m->robot, false);
  Extreme e = search(quick, d, 1.0, 42);
  // The best point, evaluated thoroughly and with Gamma from the RNEA alone.
  const auto gamma_best = christoffel_from_rnea(*m, e.at);
  SmallVec v;
  e.value = std::max(e.value, thorough_k_c_at(gamma_best, &v));
  {  // C(x, v) v straight from the RNEA at the best direction agrees with Gamma[v, v].
    DataTpl<double> data(m->point);
    const VectorX<double> q = e.at, qd = v;
    const double direct = coriolis_times_velocity(m->point, data, q, qd).norm();
    EXPECT_LE(relative(direct, gamma_vv(christoffel_from_crba(*m, e.at), v)), 1e-8) << "RNEA vs CRBA derivatives";
  }
  const Eigen::VectorXd w = witness_of(c, m->robot);
  ASSERT_EQ(w.size(), n);
  EXPECT_TRUE(inside(d, w));
  EXPECT_TRUE(c.valid) << c.note;
  check(m->label, c, e, thorough_k_c_at(christoffel_from_rnea(*m, w)));
}

// k_K, k_B against the tensor norm sampled over the passive domain; the witness names the
// passive point and then its direction's angles, at which the norm along v must reach c.lower.
void check_derivative_norm(const Loaded& m, bool stiffness, const CertifiedConstant& c, std::uint64_t seed) {
  const int np = m.robot.n_passive;
  const Box p = domain_of(m.robot, true);
  const Quantity f = [&](const Eigen::VectorXd& xp) { return derivative_norm(suspension_slopes(m.robot, stiffness, xp)); };
  // Each sample is a sup over directions (a dozen alternating maximisations): fewer samples,
  // refined by compass search, than for the pointwise quantities.
  constexpr std::size_t kNormSamples = kSamples / 50;
  const Extreme e = search(f, p, 1.0, seed, kNormSamples, 4);
  ASSERT_EQ(c.witness.size(), static_cast<std::size_t>(2 * np - 1));
  Eigen::VectorXd w(np), angles(np - 1);
  for (int i = 0; i < 2 * np - 1; ++i) {
    EXPECT_EQ(c.witness[i].first, i < np ? m.robot.coordinates[i].name : "direction_angle_" + std::to_string(i - np + 1));
    (i < np ? w[i] : angles[i - np]) = c.witness[i].second;
  }
  EXPECT_TRUE(inside(p, w));
  EXPECT_TRUE(c.valid) << c.note;
  const double along_witness = spectral_norm(along(suspension_slopes(m.robot, stiffness, w), direction_of(angles, np)));
  EXPECT_GE(along_witness, c.lower * (1 - 1e-6)) << c.name() << ": the witness direction does not attain the lower bound";
  check(m.label, c, e, f(w), kWitnessTolerance, 0, kNormSamples);
}

TEST_P(ConstantsSoundness, SuspensionDerivativeNorms) {
  const Loaded* m = &model(GetParam());
  const ConstantsOptions o = budget(2);
  check_derivative_norm(*m, true, certify_constant(m->robot, ConstantId::kKK, o), 51);
  check_derivative_norm(*m, false, certify_constant(m->robot, ConstantId::kKB, o), 52);
}

TEST_P(ConstantsSoundness, SuspensionLargestEigenvalues) {
  const Loaded* m = &model(GetParam());
  const ConstantsOptions o = budget(2);
  const Box p = domain_of(m->robot, true);
  for (bool stiffness : {true, false}) {
    const CertifiedConstant c = stiffness ? certify_constant(m->robot, ConstantId::kMaxLambdaMaxKs, o) : certify_constant(m->robot, ConstantId::kMaxLambdaMaxBs, o);
    const Quantity f = [&](const Eigen::VectorXd& xp) {
      return eigenvalues_of_symmetric_part(suspension_at(m->robot, stiffness, xp)).maxCoeff();
    };
    const Extreme e = search(f, p, 1.0, stiffness ? 61 : 62);
    const Eigen::VectorXd w = witness_of(c, m->robot);
    ASSERT_EQ(w.size(), p.size());
    EXPECT_TRUE(inside(p, w));
    EXPECT_TRUE(c.valid) << c.note;
    check(m->label, c, e, f(w));
  }
}

// k_x: equilibria from Newton's method at sampled x_a, from x_p = 0 and from a random x_p;
// then a compass search over x_a continuing the best equilibria. Returns the best found.
Extreme search_equilibria(const Loaded& m, std::uint64_t seed) {
  const int np = m.robot.n_passive, n = m.robot.nq();
  const Box d = domain_of(m.robot, false);
  EquilibriumSolver solver(m);
  std::mt19937_64 rng(seed);
  auto uniform = [&](int i) { return std::uniform_real_distribution<double>(d.lo[i], d.hi[i])(rng); };
  Extreme e;
  std::vector<std::pair<double, Eigen::VectorXd>> best;
  const int refine = 4;
  auto consider = [&](const Eigen::VectorXd& x) {
    const double v = x.head(np).norm();
    ++e.samples;
    if (static_cast<int>(best.size()) < refine) return best.emplace_back(v, x), void();
    auto worst = std::min_element(best.begin(), best.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (v > worst->first) *worst = {v, x};
  };
  for (std::size_t tried = 0; tried < kSamples; ++tried) {
    Eigen::VectorXd x(n);
    for (int i = np; i < n; ++i) x[i] = uniform(i);
    x.head(np).setZero();
    if (auto s = solver.solve(x)) consider(*s);
    if (tried % 10 == 0) {  // other branches of equilibria, if any
      for (int i = 0; i < np; ++i) x[i] = uniform(i);
      if (auto s = solver.solve(x, 20)) consider(*s);
    }
  }
  // Continuation: a compass search over x_a, Newton warm-started from the current equilibrium.
  const Box active{d.lo.tail(n - np), d.hi.tail(n - np)};
  for (const auto& [v, start] : best) {
    if (better(v, e.value, 1.0)) e.value = v, e.at = start;
    Eigen::VectorXd current = start;
    const Quantity f = [&](const Eigen::VectorXd& xa) {
      Eigen::VectorXd x = current;
      x.tail(n - np) = xa;
      const auto s = solver.solve(x);
      if (!s) return kNaN;
      current = *s;
      return s->head(np).norm();
    };
    const Eigen::VectorXd xa = compass_search(f, start.tail(n - np), active, 1.0, 1000);
    current = start;
    if (const double fy = f(xa); better(fy, e.value, 1.0)) e.value = fy, e.at = current;
  }
  return e;
}

void check_k_x(const Loaded& m, const CertifiedConstant& c) {
  const int np = m.robot.n_passive;
  const Box d = domain_of(m.robot, false);
  EquilibriumSolver solver(m);
  const Extreme e = search_equilibria(m, 71);
  ASSERT_TRUE(std::isfinite(e.value)) << "no equilibrium found in the passive domain";
  // The witness is a (Krawczyk-proven) equilibrium; Newton from it stays there.
  const Eigen::VectorXd w = witness_of(c, m.robot);
  ASSERT_EQ(w.size(), m.robot.nq());
  EXPECT_TRUE(inside(d, w));
  const auto rw = solver.residual(w);
  EXPECT_LE(rw.r.norm(), 1e-8 * (1 + rw.scale)) << "the k_x witness is not an equilibrium";
  const auto polished = solver.solve(w);
  ASSERT_TRUE(polished.has_value());
  EXPECT_LE((polished->head(np) - w.head(np)).norm(), 1e-8 * (1 + w.head(np).norm()));
  if (!c.valid) std::cout << "[ note      ] " << m.label << " k_x not proven: " << c.note << "\n";
  // The witness value is the lower end of ||x_p|| over a Krawczyk box of relative radius up to
  // 1e-6 per coordinate: it lies below ||x_p*||, within about 1e-6 (1 + |x|) / ||x_p*||.
  check(m.label, c, e, polished->head(np).norm(), 1e-5);
}

TEST_P(ConstantsSoundness, EquilibriumBound) {
  const Loaded* m = &model(GetParam());
  check_k_x(*m, certify_constant(m->robot, ConstantId::kKx, budget(seconds_for(*m, 2, 3))));
}

// min over ||x_p|| <= k_x of lambda_min of the symmetric parts: sampled in the ball of radius
// k_x.lower (inside the exact ball whatever k_x exactly is).
void check_ball_minima(const Loaded& m) {
  const ConstantsOptions o = budget(2);
  const CertifiedConstant kx = certify_constant(m.robot, ConstantId::kKx, budget(seconds_for(m, 2, 3)));
  const Interval kx_enclosure(kx.lower, kx.upper);
  const double radius = kx.lower;
  const Box p = domain_of(m.robot, true);
  Box ball_box = p;  // the passive domain cut to [-radius, radius]
  for (int i = 0; i < p.size(); ++i)
    ball_box.lo[i] = std::max(p.lo[i], -radius), ball_box.hi[i] = std::min(p.hi[i], radius);
  for (bool stiffness : {true, false}) {
    const CertifiedConstant c = stiffness ? certify_ball_minimum(m.robot, ConstantId::kMinLambdaMinKs, kx_enclosure, o)
                                          : certify_ball_minimum(m.robot, ConstantId::kMinLambdaMinBs, kx_enclosure, o);
    const Quantity f = [&](const Eigen::VectorXd& xp) {
      if (xp.norm() > radius) return kNaN;
      return eigenvalues_of_symmetric_part(suspension_at(m.robot, stiffness, xp)).minCoeff();
    };
    const Extreme e = search(f, ball_box, -1.0, stiffness ? 81 : 82);
    const Eigen::VectorXd w = witness_of(c, m.robot);
    ASSERT_EQ(w.size(), p.size());
    EXPECT_TRUE(inside(p, w));
    EXPECT_LE(w.norm(), radius * (1 + 1e-12)) << c.name() << ": witness outside ||x_p|| <= k_x.lower";
    EXPECT_TRUE(c.valid) << c.note;
    const Eigen::MatrixXd at_w = suspension_at(m.robot, stiffness, w);
    check(m.label, c, e, eigenvalues_of_symmetric_part(at_w).minCoeff(), kWitnessTolerance, at_w.norm());
  }
}

TEST_P(ConstantsSoundness, SuspensionSmallestEigenvaluesOnEquilibriumBall) {
  const Loaded* m = &model(GetParam());
  check_ball_minima(*m);
}

TEST(ConstantsSoundnessSmallPassive, SuspensionSmallestEigenvaluesOnEquilibriumBall) {
  check_ball_minima(rover_small());
}

// ----------------------------------------------------------------------------------------
// End to end: `fbverify eval --json` at the witness of lambda_max_H
// ----------------------------------------------------------------------------------------

// Without a proven equilibrium k_x's lower end is -inf: the exact k_x may then be 0, so the
// attained side must come from x_p = 0 alone (not from the whole passive domain).
TEST(ConstantsSoundnessUnprovenEquilibrium, AttainedSideOfBallMinimaNeedsNoEquilibrium) {
  const Loaded& m = rover_small();
  const CertifiedConstant kx = certify_constant(m.robot, ConstantId::kKx, budget(1));
  const Interval unproven = Interval::raw(-std::numeric_limits<double>::infinity(), kx.upper);
  for (bool stiffness : {true, false}) {
    const CertifiedConstant c = stiffness ? certify_ball_minimum(m.robot, ConstantId::kMinLambdaMinKs, unproven, budget(1))
                                          : certify_ball_minimum(m.robot, ConstantId::kMinLambdaMinBs, unproven, budget(1));
    const Eigen::MatrixXd at_zero = suspension_at(m.robot, stiffness, Eigen::VectorXd::Zero(m.robot.n_passive));
    const double value_at_zero = eigenvalues_of_symmetric_part(at_zero).minCoeff();
    std::cout << fmt::format("[ unproven  ] {} with k_x = [-inf, {:.6g}]: [{:.10g}, {:.10g}], lambda_min at x_p = 0: {:.10g}\n",
                             c.name(), kx.upper, c.lower, c.upper, value_at_zero);
    EXPECT_GE(c.upper, value_at_zero - kDoubleTolerance * at_zero.norm())
        << c.name() << ": the attained side is below the value at the only point every ball holds";
    EXPECT_LE(c.lower, value_at_zero + kDoubleTolerance * at_zero.norm()) << c.name();
  }
}

// ----------------------------------------------------------------------------------------
// The inclusion functions themselves, on small boxes
// ----------------------------------------------------------------------------------------
// With a small budget the global enclosures of k_g, k_C and lambda_min_H stay loose, and a
// loose bound hides a wrong one. So each constant's objective (constant_problem(), the exact
// problem its function solves) is also evaluated on small random boxes (relative widths 1e-6
// to 1e-1) around random points, where its enclosure is tight, and must contain the double
// value at sampled points of the box. k_C: only the upper side (the double value at a point is
// itself a lower estimate of a supremum over directions). k_x: boxes around equilibria found
// by Newton's method must not be excluded and must enclose ||x_p*||. min_lambda_min_*: boxes
// around points of the ball must not be excluded.

// The constant's function at a point, in double (NaN: infeasible), and the magnitude its
// rounding error is relative to.
struct PointQuantity {
  Quantity f;
  std::function<double(const Eigen::VectorXd&)> scale = [](const Eigen::VectorXd&) { return 0.0; };
  bool upper_only = false;
};

PointQuantity point_quantity(const Loaded& m, const std::string& name, double radius) {
  const auto eig = [&m](const Eigen::VectorXd& x) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(mass_matrix_at(m, x), Eigen::EigenvaluesOnly).eigenvalues();
  };
  const auto norm_of = [](Eigen::MatrixXd mat) { return mat.norm(); };
  if (name == "lambda_max_H") return {[eig](const Eigen::VectorXd& x) { return eig(x).maxCoeff(); }};
  if (name == "lambda_min_H")
    return {[eig](const Eigen::VectorXd& x) { return eig(x).minCoeff(); },
            [&m](const Eigen::VectorXd& x) { return mass_matrix_at(m, x).norm(); }};
  if (name == "max_norm_g")
    return {[&m](const Eigen::VectorXd& x) {
      const VectorX<double> q = x;
      return effective_gravity<double>(m.robot, m.point, q).norm();
    }};
  if (name == "k_g")
    return {[&m](const Eigen::VectorXd& x) { return Eigen::JacobiSVD<Eigen::MatrixXd>(gravity_jacobian_at(m, x)).singularValues()[0]; }};
  if (name == "k_C") {
    const auto starts = std::make_shared<std::vector<SmallVec>>(random_unit_vectors(m.robot.nq(), 8, 43));
    return {[&m, starts](const Eigen::VectorXd& x) { return sup_over_directions(christoffel_from_crba(m, x), *starts, 40); },
            [](const Eigen::VectorXd&) { return 0.0; }, true};
  }
  if (name == "k_K" || name == "k_B") {
    const bool stiffness = name == "k_K";
    const int np = m.robot.n_passive;
    return {[&m, stiffness, np](const Eigen::VectorXd& x) {
              return spectral_norm(along(suspension_slopes(m.robot, stiffness, x.head(np)), direction_of(x.tail(np - 1), np)));
            },
            // Central differences carry a relative error far below 1e-3 of the slopes' size.
            [&m, stiffness, np](const Eigen::VectorXd& x) {
              double s = 0;
              for (const auto& a : suspension_slopes(m.robot, stiffness, x.head(np))) s += a.norm();
              return 1e6 * s;
            }};
  }
  const bool stiffness = name.find("K_s") != std::string::npos;
  const bool largest = name.rfind("max_", 0) == 0;
  return {[&m, stiffness, largest, radius](const Eigen::VectorXd& xp) {
            if (!largest && xp.norm() > radius) return kNaN;
            const Eigen::VectorXd ev = eigenvalues_of_symmetric_part(suspension_at(m.robot, stiffness, xp));
            return largest ? ev.maxCoeff() : ev.minCoeff();
          },
          [&m, stiffness, norm_of](const Eigen::VectorXd& xp) { return norm_of(suspension_at(m.robot, stiffness, xp)); }};
}

// A random box inside `domain` containing x, of relative width 10^U(-6, -1) per side.
bnb::Box box_around(const Eigen::VectorXd& x, const bnb::Box& domain, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double relative_width = std::pow(10.0, -6.0 + 5.0 * unit(rng));
  bnb::Box b(domain.size());
  for (std::size_t i = 0; i < domain.size(); ++i) {
    const double w = relative_width * (domain[i].upper() - domain[i].lower());
    const double lo = std::max(domain[i].lower(), x[static_cast<Eigen::Index>(i)] - unit(rng) * w);
    b[i] = Interval(lo, std::min(domain[i].upper(), lo + w));
  }
  return b;
}

struct EnclosureStats {
  std::size_t boxes = 0, points = 0;
  double worst_excess = 0;  // largest (value - enclosure side) / scale seen, <= 0 when sound
};

// The objective's enclosure on the box, mapped to the constant (to_constant is increasing).
Interval constant_enclosure(const ConstantProblem& p, const bnb::Evaluation& e) {
  if (!p.to_constant) return e.value;
  return Interval::raw(p.to_constant(e.value.lower()).lower(), p.to_constant(e.value.upper()).upper());
}

void check_enclosures(const Loaded& m, const std::string& name, double radius, int boxes, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const ConstantProblem p = constant_problem(m.robot, *constant_id_of(name), radius);
  const PointQuantity q = point_quantity(m, name, radius);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  EnclosureStats stats;
  const int n = static_cast<int>(p.domain.size());
  for (int b = 0; b < boxes; ++b) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = p.domain[i].lower() + unit(rng) * (p.domain[i].upper() - p.domain[i].lower());
    if (!std::isfinite(q.f(x))) {
      --b;  // outside the feasible set (the ball): draw again
      continue;
    }
    const bnb::Box box = box_around(x, p.domain, rng);
    bnb::Evaluation e;
    Interval enclosure;
    {
      RoundingScope rounding;
      e = p.objective->evaluate(box);
      enclosure = constant_enclosure(p, e);
    }
    ++stats.boxes;
    ASSERT_FALSE(e.infeasible) << "SOUNDNESS: " << m.label << " " << name << ": a box holding a feasible point was excluded";
    for (int k = 0; k < 4; ++k) {  // x itself, then random points of the box
      Eigen::VectorXd y = x;
      if (k > 0)
        for (int i = 0; i < n; ++i) y[i] = box[i].lower() + unit(rng) * (box[i].upper() - box[i].lower());
      const double v = q.f(y);
      if (!std::isfinite(v)) continue;
      ++stats.points;
      const double tol = kDoubleTolerance * std::max({std::fabs(v), enclosure.magnitude() == INFINITY ? 0.0 : enclosure.magnitude(), q.scale(y)});
      stats.worst_excess = std::max(stats.worst_excess, (v - enclosure.upper()) / std::max(tol, 1e-300) * kDoubleTolerance);
      EXPECT_LE(v, enclosure.upper() + tol) << "SOUNDNESS: " << m.label << " " << name << " = " << fmt::format("{:.17g}", v)
                                            << " above the box enclosure's upper end " << fmt::format("{:.17g}", enclosure.upper());
      if (!q.upper_only) {
        stats.worst_excess = std::max(stats.worst_excess, (enclosure.lower() - v) / std::max(tol, 1e-300) * kDoubleTolerance);
        EXPECT_GE(v, enclosure.lower() - tol) << "SOUNDNESS: " << m.label << " " << name << " = " << fmt::format("{:.17g}", v)
                                              << " below the box enclosure's lower end " << fmt::format("{:.17g}", enclosure.lower());
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
  std::cout << fmt::format("[ enclosure ] {:<20} {:<19} {} boxes, {} points inside their enclosures ({:.1f} s)\n", m.label,
                           name, stats.boxes, stats.points, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// Boxes around equilibria (Newton from random x_a) are never excluded and enclose ||x_p*||.
void check_equilibrium_enclosures(const Loaded& m, int boxes, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const ConstantProblem p = constant_problem(m.robot, ConstantId::kKx);
  const int np = m.robot.n_passive, n = m.robot.nq();
  EquilibriumSolver solver(m);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int done = 0;
  for (int attempt = 0; attempt < 20 * boxes && done < boxes; ++attempt) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i)
      x[i] = i < np ? 0.0 : p.domain[i].lower() + unit(rng) * (p.domain[i].upper() - p.domain[i].lower());
    const auto s = solver.solve(x);
    if (!s) continue;
    const bnb::Box box = box_around(*s, p.domain, rng);
    bnb::Evaluation e;
    {
      RoundingScope rounding;
      e = p.objective->evaluate(box);
    }
    ++done;
    ASSERT_FALSE(e.infeasible) << "SOUNDNESS: " << m.label << " k_x: a box holding the equilibrium "
                               << s->transpose() << " was excluded";
    const double v = s->head(np).norm();
    EXPECT_LE(v, e.value.upper() * (1 + kDoubleTolerance));
    EXPECT_GE(v, e.value.lower() * (1 - kDoubleTolerance));
  }
  EXPECT_GE(done, boxes / 2) << "too few equilibria found";
  std::cout << fmt::format("[ enclosure ] {:<20} {:<19} {} boxes around equilibria, none excluded ({:.1f} s)\n", m.label, "k_x",
                           done, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

TEST_P(ConstantsSoundness, InclusionFunctionsOnSmallBoxes) {
  const Loaded& m = model(GetParam());
  // Fewer boxes where an evaluation is dear (second derivatives by nested duals: k_g, k_K).
  for (const auto& [name, boxes] : std::vector<std::pair<std::string, int>>{
           {"lambda_max_H", 1000}, {"lambda_min_H", 1000}, {"max_norm_g", 1000}, {"k_g", 150}, {"k_C", 300},
           {"k_K", 300}, {"k_B", 1000}, {"max_lambda_max_K_s", 1000}, {"max_lambda_max_B_s", 1000}}) {
    SCOPED_TRACE(name);
    check_enclosures(m, name, 0, boxes, 91);
  }
  // The ball of a radius inside the passive domain, so that the exclusion test has work.
  const double radius = 0.5 * domain_of(m.robot, true).hi.minCoeff();
  for (const char* name : {"min_lambda_min_K_s", "min_lambda_min_B_s"}) {
    SCOPED_TRACE(name);
    check_enclosures(m, name, radius, 1000, 93);
  }
  check_equilibrium_enclosures(m, 300, 94);
}

// Nine coordinates (the 6-joint Jaco on the rover): where narrowing the passive ranges by the
// affine form matters, every box around an equilibrium keeps it.
TEST(ConstantsSoundnessJaco, EquilibriumEnclosures) { check_equilibrium_enclosures(jaco_on_rover(), 300, 95); }

#ifdef FBV_BINARY
std::string run(const std::string& command, int* status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), pipe)) out.append(buffer.data(), got);
  *status = pclose(pipe);
  return out;
}

TEST_P(ConstantsSoundness, EvalReproducesLambdaMaxHWitness) {
  const Loaded& m = model(GetParam());
  const CertifiedConstant c = certify_constant(m.robot, ConstantId::kLambdaMaxH, budget(2));
  std::string state;
  for (const auto& [name, value] : c.witness) state += (state.empty() ? "" : ",") + fmt::format("{}={:.17g}", name, value);
  int status = -1;
  const std::string out =
      run(fmt::format("'{}' eval '{}' --state '{}' --json", FBV_BINARY, m.robot.model_file.string(), state), &status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  const int n = m.robot.nq();
  ASSERT_EQ(j.at("H").size(), static_cast<std::size_t>(n));
  Eigen::MatrixXd h(n, n);
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k) h(r, k) = j.at("H").at(r).at(k).get<double>();
  const double at_witness = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  std::cout << fmt::format("[ eval      ] {} lambda_max_H witness: eval gives {:.17g}, certified [{:.17g}, {:.17g}]\n",
                           m.label, at_witness, c.lower, c.upper);
  // eval works in double on the midpoint model, like the search here: the certified lower
  // bound (a rigorous bound of lambda_max(H) at the witness) is reproduced to 1e-6.
  EXPECT_GE(at_witness, c.lower * (1 - kDoubleTolerance));
  EXPECT_LE(relative(at_witness, c.lower), kWitnessTolerance);
  EXPECT_LE(at_witness, c.upper * (1 + kDoubleTolerance));
}
#endif

}  // namespace
}  // namespace fbv
