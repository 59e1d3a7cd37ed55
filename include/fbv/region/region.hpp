// Stability regions (paper Section IV, eqs. (15), (26), (56)-(61), Fig. 3 and Fig. 5) from
// certified constants, with {l > 0} excluded by interval evaluation over adaptive cells.
// Everything is a function of four norms, n = (||x~_p||, ||x~_a||, ||xd_p||, ||xd_a||). Two
// levels: the paper's construction per slice, reproduced, not an invariance proof; and the sound
// level, whose region {xi_sound + alpha/2 a~^T K_I a~ < c} is positively invariant and attracted
// to the equilibrium. The formulas, and what each level proves: docs/region.md.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fbv/conditions/conditions.hpp"
#include "fbv/constants/constants.hpp"
#include "fbv/core/eigen.hpp"

namespace fbv {

template <class S>
struct NormsOf {
  S xp, xa, vp, va;  // ||x~_p||, ||x~_a||, ||xd_p||, ||xd_a||, all >= 0
};
using Norms = NormsOf<double>;
using NormBox = NormsOf<Interval>;

// min over ||x_p|| <= radius of lambda_min of the symmetric parts of K_s and B_s (proven lower
// bounds). Along a trajectory ||x_p|| <= ||x_p*|| + ||x~_p|| <= k_x + ||x~_p||.
struct SuspensionFloor {
  double radius = 0, K_s = 0, B_s = 0;
};

// The certified numbers the region estimate uses: the enclosures of the conditions' constants,
// and the region's own on their conservative side (upper bounds of suprema, lower bounds of
// infima); alpha is the gains' enclosure. The estimate reads the upper ends of the conditions'
// suprema (the accessors): xi, psi and ell grow with each.
struct RegionConstants {
  ConditionConstants conditions;
  Interval alpha;
  double lambda_min_H = 0;
  double lambda_max_K = 0;  // max(max lambda_max(K_s), lambda_max(K_P - K_I/alpha))
  double lambda_max_B = 0;  // max(max lambda_max(B_s), lambda_max(K_D))
  double lambda_min_KPI = 0, lambda_min_KD = 0;  // lambda_min(K_P - K_I/alpha), lambda_min(K_D)
  double lambda_min_KI = 0, lambda_max_KI = 0;
  double m_tot_g = 0;     // m_tot |g| (57)
  double max_norm_g = 0;  // max over D of ||g(x)|| >= max ||g(x_d)||
  double k_C = 0, k_B = 0;
  double lambda_max_H() const { return conditions.lambda_max_H.upper(); }
  double k_g() const { return conditions.k_g.upper(); }
  double k_K() const { return conditions.k_K.upper(); }
  double k_x() const { return std::fmax(conditions.k_x.upper(), 0.0); }  // a norm: no proven equilibrium gives -inf
  double skew_K() const { return conditions.skew_K.upper(); }  // max ||skew part|| of K_s, B_s
  double skew_B() const { return conditions.skew_B.upper(); }
  template <class S>
  S coupling(const S& a) const {  // suspension_coupling
    return suspension_coupling(S(k_K()), S(k_x()), S(skew_K()), S(skew_B()), a);
  }
  std::vector<SuspensionFloor> floors;  // increasing radius, the first >= k_x
  // The largest ||x~_p|| keeping x_p* + x~_p in the passive box (min half-width - k_x), and the
  // largest ||x~_a|| the active box allows (infinite when every active joint is continuous).
  double passive_reach = 0;
  double active_reach = std::numeric_limits<double>::infinity();
};

// xi = h/2 (||xd|| + a ||x~||)^2 + q/2 ||x~||^2 + m ||x~_p|| + G ||x~||: (59) with h =
// lambda_max(H), a = alpha, q = lambda_max(K) + alpha lambda_max(B) - alpha^2 lambda_min(H),
// m = m_tot g, G = max ||g(x_d)||; the sound form has q + k_g and m = G = 0. Upper bounds:
// xi grows with every coefficient, so these numbers are what a sampler needs.
struct XiCoefficients {
  double h = 0, alpha = 0, q = 0, m = 0, G = 0;
};
XiCoefficients xi_paper_coefficients(const RegionConstants& c);
XiCoefficients xi_sound_coefficients(const RegionConstants& c);

// xi: (59), an upper bound of V - V(x_d) without the integral term (the paper's form leaves the
// constant c of (58) out; the sound form bounds the potential's remainder by k_g ||x~||^2 / 2);
// psi: a lower bound of V - V(x_d) from (15); ell: l, an upper bound of dV/dt, (26) evaluated
// with eigenvalue bounds (= (60) without its second count of alpha k_K k_x ||x~_p||^2).
// Enclosures (Interval, needs a RoundingScope) and plain double values (for tests).
template <class S>
S xi(const XiCoefficients& k, const NormsOf<S>& n);
template <class S>
S psi(const RegionConstants& c, const NormsOf<S>& n);
template <class S>
S ell(const RegionConstants& c, const NormsOf<S>& n);

// The floor that holds for every x_p with ||x~_p|| <= xp_upper; nullptr beyond the last one.
const SuspensionFloor* floor_for(const RegionConstants& c, double xp_upper);

// Near the origin l <= -mu rho^2 + kappa rho^3 (rho = ||n||), mu the smallest eigenvalue of the
// quadratic part's negative (positive exactly when (46)-(49)-like inequalities hold on the
// first floor): l < 0 for 0 < rho < mu / kappa. Returns that radius (0 when mu <= 0).
struct OriginBall {
  double mu = 0, kappa = 0, radius = 0;
};
OriginBall origin_ball(const RegionConstants& c);

enum class Slice { kActiveRest, kPassiveRest };
const char* to_string(Slice s);       // "active-rest", "passive-rest"
std::optional<Slice> slice_from_string(const std::string& s);

// What stopped a level from growing (kOrigin: no origin ball at all; kOriginBall: the analytic
// inner level below, when the cell search does not get past it).
enum class Limit { kEll, kPassiveDomain, kActiveDomain, kSearchBox, kBudget, kOrigin, kOriginBall };
const char* to_string(Limit l);

struct LevelResult {
  double level = 0;       // every c < level is verified
  Limit limited_by = Limit::kEll;
  std::size_t cells = 0;  // cells evaluated
  bool budget_exhausted = false;
  double inner = 0;       // sound level only: inner_level(), a floor of `level`
};

struct RegionOptions {
  std::size_t max_cells = 2'000'000;  // per level search; exhausted: the level reached so far
  double time_limit_seconds = 0;    // per level search; 0: none
  // Bisections of one cell. The origin ball is tiny beside the velocity extent of the sound
  // search box (it grows like 1/sqrt(lambda_min(H))), so reaching it takes ~15 per axis.
  int max_depth = 120;
};

// A box in norm space: which of the four norms vary (the others are 0) and how far.
struct SearchBox {
  std::array<bool, 4> free{};
  std::array<double, 4> extent{};
  std::array<Limit, 4> face{};  // what reaching extent[i] means
};
SearchBox search_box(const RegionConstants& c, std::optional<Slice> slice, bool sound);

// The level of the sublevel function (xi_paper in a slice, or psi in four norms), by best-first
// search: cells are popped in increasing order of their lower bound; a cell is resolved when l
// < 0 on it (or it lies in the origin ball) and it does not touch a face of the box; the
// first unresolved cell that cannot be split gives the level. Rigorous at every step.
LevelResult paper_level(const RegionConstants& c, Slice slice, const RegionOptions& o);
LevelResult sound_level(const RegionConstants& c, const RegionOptions& o);

// A lower bound of the largest c with {psi <= c} inside the origin ball and the domain, from
// psi >= lambda_H/2 (||xd|| - alpha ||x~||)^2 + q/2 ||x~||^2 (q: psi's smallest position
// coefficient over the floors): every c below it is verified without any cell. 0 when q or
// lambda_min(H) is not proven positive, or there is no ball. sound_level() never reports less.
double inner_level(const RegionConstants& c, const OriginBall& ball);

// Rectangle bounds on the four norms: `extent` (each norm's largest value with the others 0,
// an upper bound) and `inscribed` (a box of the same proportions inside the region: every state
// with norms within it satisfies xi < level).
struct NormRectangle {
  Norms extent{}, inscribed{};
};
NormRectangle rectangle(const XiCoefficients& k, double level, const std::array<bool, 4>& free);

// A cover of a 2-D slice's {l >= 0} by cells not proven l < 0 at quadtree depth `depth` (for
// figures), runs along x merged: [x_lo, x_hi, y_lo, y_hi].
std::vector<std::array<double, 4>> ell_unproven_cells(const RegionConstants& c, Slice slice, double x_max,
                                                      double y_max, int depth);

struct SliceRegion {
  Slice slice;
  LevelResult paper;
  NormRectangle paper_rectangle, sound_rectangle;
};

struct RegionResult {
  std::string model, gains;
  int n_passive = 0;
  Verdict verdict = Verdict::kInconclusive;
  bool guaranteed = false;   // verdict certified, origin ball proven and sound level > 0
  std::string why_not;       // when not guaranteed
  RegionConstants constants;
  XiCoefficients xi_paper, xi_sound;
  OriginBall origin;
  LevelResult sound;
  double integrator_from_zero = 0;  // bound of alpha/2 a~^T K_I a~ with zero integrator, x~_a = 0
  std::vector<SliceRegion> slices;
};

// alpha/2 a~^T K_I a~ <= this, when the integrator starts at zero and x~_a(0) is given:
// a~(0) = -x~_a(0)/alpha - K_I^{-1} g_a(x_d) (from (6), (8), (13)).
double integral_term_from_zero_integrator(const RegionConstants& c, double norm_x_tilde_a);

// True when the state lies in the proven region: xi_sound(norms) + integral_term < level
// (enclosed in interval arithmetic). integral_term = alpha/2 a~^T K_I a~ (0: integrator
// preloaded with K_I^{-1} g_a(x_d)). Always false when the region is not guaranteed.
bool inside_region(const RegionResult& r, const Eigen::VectorXd& x_tilde, const Eigen::VectorXd& x_dot,
                   double integral_term = 0.0);
// The same test on enclosures (x~ through an enclosed equilibrium, the integral term enclosed):
// true only when it holds for every point of them. Returns the upper bound of xi_sound +
// integral term in `bound` (+inf beyond the reaches). Needs a RoundingScope.
bool inside_region(const RegionResult& r, const IntervalVectorX& x_tilde, const IntervalVectorX& x_dot,
                   const Interval& integral_term, double* bound = nullptr);

// Everything above for a model and gains, given the certified constants; the floors are
// computed here (B&B over balls of the passive domain).
// How far inside the active ranges the targets must be for x_a,d + x~_a to stay in D: the
// region's ||x~_a|| extent.
double active_target_margin(const RegionResult& r);

RegionResult compute_region(const RobotModel& robot, const Gains& gains, const Interval& alpha,
                            const ConstantsReport& report, const ConstantsOptions& constants_options,
                            const std::vector<Slice>& slices, const RegionOptions& options);

// The RegionConstants of a model, gains and report (floors at `radii`, computed with B&B).
RegionConstants region_constants(const RobotModel& robot, const Gains& gains, const Interval& alpha,
                                 const ConstantsReport& report, const ConstantsOptions& constants_options,
                                 int floor_count = 4);

}  // namespace fbv
