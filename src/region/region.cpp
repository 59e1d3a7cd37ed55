#include "fbv/region/region.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <queue>
#include <tuple>

#include "fbv/bnb/cover.hpp"
#include "fbv/linalg/symmetric_eigen_bounds.hpp"

namespace fbv {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double sq(double x) { return x * x; }
Interval sq(const Interval& x) { return sqr(x); }
double upper_of(double x) { return x; }
double upper_of(const Interval& x) { return x.upper(); }
using std::sqrt;

// alpha as the scalar type: its enclosure for intervals, its midpoint for plain values.
template <class S>
S alpha_of(const RegionConstants& c) {
  if constexpr (std::is_same_v<S, Interval>)
    return c.alpha;
  else
    return c.alpha.midpoint();
}

// "Anything": what psi and l are where no floor applies (beyond the passive domain).
template <class S>
S anything() {
  if constexpr (std::is_same_v<S, Interval>)
    return Interval::entire();
  else
    return std::numeric_limits<double>::quiet_NaN();
}

template <class S>
S norm2(const S& a, const S& b) {
  return sqrt(sq(a) + sq(b));
}

}  // namespace

const SuspensionFloor* floor_for(const RegionConstants& c, double xp_upper) {
  const double needed = next_up(c.k_x() + xp_upper);  // >= k_x + xp_upper in any rounding mode
  for (const auto& f : c.floors)
    if (f.radius >= needed) return &f;
  return nullptr;
}

XiCoefficients xi_paper_coefficients(const RegionConstants& c) {
  RoundingScope rounding;
  const Interval a = c.alpha;
  XiCoefficients k;
  k.h = c.lambda_max_H();
  k.alpha = a.upper();
  k.q = (Interval(c.lambda_max_K) + a * Interval(c.lambda_max_B) - sqr(a) * Interval(c.lambda_min_H)).upper();
  k.m = c.m_tot_g;
  k.G = c.max_norm_g;
  return k;
}

XiCoefficients xi_sound_coefficients(const RegionConstants& c) {
  RoundingScope rounding;
  XiCoefficients k = xi_paper_coefficients(c);
  k.q = (Interval(k.q) + Interval(c.k_g())).upper();
  k.m = k.G = 0;
  return k;
}

template <class S>
S xi(const XiCoefficients& k, const NormsOf<S>& n) {
  const S xt = norm2(n.xp, n.xa), xd = norm2(n.vp, n.va);
  const S half(0.5);
  return half * S(k.h) * sq(xd + S(k.alpha) * xt) + half * S(k.q) * sq(xt) + S(k.m) * n.xp + S(k.G) * xt;
}

// V - V(x_d) >= 1/2 s^T H s + 1/2 x~^T (K - alpha^2 H + alpha B) x~ - k_g/2 ||x~||^2 (the
// integral term is >= 0), with ||s|| >= | ||xd|| - alpha ||x~|| | and K, B block-diagonal.
template <class S>
S psi(const RegionConstants& c, const NormsOf<S>& n) {
  const SuspensionFloor* f = floor_for(c, upper_of(n.xp));
  if (!f) return anything<S>();
  const S a = alpha_of<S>(c), half(0.5), kg(c.k_g()), lam(c.lambda_max_H());
  const S xt = norm2(n.xp, n.xa), xd = norm2(n.vp, n.va);
  const S passive = S(f->K_s) - sq(a) * lam - kg + a * S(f->B_s);
  const S active = S(c.lambda_min_KPI) - sq(a) * lam - kg + a * S(c.lambda_min_KD);
  return half * S(std::fmax(c.lambda_min_H, 0.0)) * sq(xd - a * xt) + half * passive * sq(n.xp) +
         half * active * sq(n.xa);
}

namespace {

// The (x~_p, xd_p) block of l, -p x^2 + k x v - r v^2. Evaluated as written on a cell, the cross
// term is charged at the cell's far corner while the squares are credited at its near one: a
// cell reaching v = 0 gets no credit for -r v^2 and l looks positive where the block is negative
// definite. Completing the square in either variable keeps the cancellation; all three forms
// are the same function, so each enclosure holds and so does their intersection.
template <class S>
S passive_block(const S& p, const S& r, const S& k, const S& x, const S& v) {
  S direct = -p * sq(x) + k * x * v - r * sq(v);
  if constexpr (std::is_same_v<S, Interval>) {
    const Interval two(2.0), four(4.0);
    if (p.lower() > 0)
      direct = intersection(direct, -p * sq(x - k / (two * p) * v) - (r - sq(k) / (four * p)) * sq(v)).value();
    if (r.lower() > 0)
      direct = intersection(direct, -(p - sq(k) / (four * r)) * sq(x) - r * sq(v - k / (two * r) * x)).value();
  }
  return direct;
}

}  // namespace

// (26) with eigenvalue bounds: the first line split over the blocks of K and B; lambda_min of
// K_s and B_s over the ball the current x_p lies in.
template <class S>
S ell(const RegionConstants& c, const NormsOf<S>& n) {
  const SuspensionFloor* f = floor_for(c, upper_of(n.xp));
  if (!f) return anything<S>();
  const S a = alpha_of<S>(c), kg(c.k_g()), lam(c.lambda_max_H()), kk = S(c.k_K()) * S(c.k_x());
  const S xt = norm2(n.xp, n.xa), vsq = sq(n.vp) + sq(n.va);
  return passive_block(a * (S(f->K_s) - kg - kk), S(f->B_s) - a * lam, c.coupling(a), n.xp, n.vp) -
         a * (S(c.lambda_min_KPI) - kg) * sq(n.xa) - (S(c.lambda_min_KD) - a * lam) * sq(n.va) +
         a * S(c.k_C) * xt * vsq + S(0.5) * (S(c.k_K()) + a * S(c.k_B)) * sq(n.xp) * n.vp;
}

template double xi<double>(const XiCoefficients&, const Norms&);
template Interval xi<Interval>(const XiCoefficients&, const NormBox&);
template double psi<double>(const RegionConstants&, const Norms&);
template Interval psi<Interval>(const RegionConstants&, const NormBox&);
template double ell<double>(const RegionConstants&, const Norms&);
template Interval ell<Interval>(const RegionConstants&, const NormBox&);

// The quadratic part of l is -[x~_p xd_p] P [x~_p xd_p]^T - alpha (lambda_min(K_P - K_I/alpha)
// - k_g) ||x~_a||^2 - (lambda_min(K_D) - alpha lambda_max(H)) ||xd_a||^2 with P = [alpha (K - k),
// -c / 2; -c / 2, B - alpha lambda_max(H)], c = k_K k_x + skew_K + alpha skew_B; its cubic part is at most
// (alpha k_C + (k_K + alpha k_B)/2) rho^3 since ||x~|| ||xd||^2 <= rho^3 and ||x~_p||^2 ||xd_p|| <= rho^3.
OriginBall origin_ball(const RegionConstants& c) {
  RoundingScope rounding;
  OriginBall best;
  const Interval a = c.alpha, lam(c.lambda_max_H()), kg(c.k_g()), kk = Interval(c.k_K()) * Interval(c.k_x());
  const Interval kappa = a * Interval(c.k_C) + Interval(0.5) * (Interval(c.k_K()) + a * Interval(c.k_B));
  const Interval cross = c.coupling(a);
  for (const auto& f : c.floors) {
    const Interval p11 = a * (Interval(f.K_s) - kg - kk), p22 = Interval(f.B_s) - a * lam;
    const Interval half_sum = (p11 + p22) / Interval(2.0), half_diff = (p11 - p22) / Interval(2.0);
    const Interval lambda_p = half_sum - sqrt(sqr(half_diff) + sqr(cross / Interval(2.0)));
    const Interval mu = min(min(lambda_p, a * (Interval(c.lambda_min_KPI) - kg)), Interval(c.lambda_min_KD) - a * lam);
    if (!(mu.lower() > 0)) continue;
    double r = (mu / kappa).lower();
    // The floor must hold on the whole ball: ||x~_p|| <= r < f.radius - k_x (the domain's faces
    // are checked apart).
    r = std::fmin(r, (Interval(f.radius) - Interval(c.k_x())).lower());
    if (r > best.radius) best = {mu.lower(), kappa.upper(), r};
  }
  return best;
}

const char* to_string(Slice s) { return s == Slice::kActiveRest ? "active-rest" : "passive-rest"; }

std::optional<Slice> slice_from_string(const std::string& s) {
  if (s == "active-rest") return Slice::kActiveRest;
  if (s == "passive-rest") return Slice::kPassiveRest;
  return std::nullopt;
}

const char* to_string(Limit l) {
  switch (l) {
    case Limit::kEll: return "ell";
    case Limit::kPassiveDomain: return "passive domain";
    case Limit::kActiveDomain: return "active domain";
    case Limit::kSearchBox: return "search box";
    case Limit::kBudget: return "budget";
    case Limit::kOrigin: return "origin";
    case Limit::kOriginBall: return "origin ball";
  }
  return "?";
}

namespace {

enum Axis { kXp = 0, kXa = 1, kVp = 2, kVa = 3 };

NormBox as_norms(const std::array<Interval, 4>& b) { return {b[kXp], b[kXa], b[kVp], b[kVa]}; }

// The box's extents: the domain's reach for the positions (a coercive bound when the active
// joints are continuous), and velocities large enough that the sublevel function exceeds, on the
// velocity faces, its value at the far end of the passive (or active) axis.
SearchBox make_box(const RegionConstants& c, const std::array<bool, 4>& free, bool sound) {
  RoundingScope rounding;
  SearchBox box;
  box.free = free;
  const XiCoefficients k = xi_paper_coefficients(c);
  const Interval a = c.alpha;
  auto sub = [&](const NormBox& n) { return sound ? psi(c, n) : xi(k, n); };
  box.extent[kXp] = c.passive_reach;
  box.face[kXp] = Limit::kPassiveDomain;
  double reference = free[kXp] ? sub({Interval(c.passive_reach), 0.0, 0.0, 0.0}).upper() : 0.0;
  const Interval q_active = sound ? Interval(c.lambda_min_KPI) - sqr(a) * Interval(c.lambda_max_H()) - Interval(c.k_g()) +
                                        a * Interval(c.lambda_min_KD)
                                  : sqr(a) * Interval(k.h) + Interval(k.q);
  if (std::isfinite(c.active_reach)) {
    box.extent[kXa] = c.active_reach;
    box.face[kXa] = Limit::kActiveDomain;
  } else {
    // Continuous joints: the axis ends where the sublevel function certainly exceeds the
    // reference (or, in a slice without x~_p, where l's positive cubic term can win).
    double end = 1.0;
    if (reference > 0 && q_active.lower() > 0) end = sqrt(Interval(2.0 * reference) / q_active).upper();
    if (!free[kXp]) end = std::fmax(end, 4.0 * std::fabs((c.lambda_min_KD - a.lower() * c.lambda_max_H()) /
                                                     std::fmax(a.lower() * c.k_C, 1e-12)));
    box.extent[kXa] = end;
    box.face[kXa] = Limit::kSearchBox;
  }
  if (free[kXa]) reference = std::fmax(reference, sub({0.0, Interval(box.extent[kXa]), 0.0, 0.0}).upper());
  const double x_far = norm2(Interval(free[kXp] ? box.extent[kXp] : 0.0), Interval(free[kXa] ? box.extent[kXa] : 0.0)).upper();
  const double curvature = sound ? c.lambda_min_H : c.lambda_max_H();
  double v = sound ? (a * Interval(x_far)).upper() : 0.0;
  v = curvature > 0 ? (Interval(v) + sqrt(Interval(2.0 * std::fmax(reference, 1e-300)) / Interval(curvature))).upper()
                    : 1e3;
  for (int i : {kVp, kVa}) {
    box.extent[i] = v * 1.01;
    box.face[i] = Limit::kSearchBox;
  }
  for (int i = 0; i < 4; ++i)
    if (!free[i]) box.extent[i] = 0;
  return box;
}

std::array<bool, 4> free_axes(std::optional<Slice> slice) {
  if (!slice) return {true, true, true, true};
  return *slice == Slice::kActiveRest ? std::array<bool, 4>{true, false, true, false}
                                      : std::array<bool, 4>{false, true, false, true};
}

std::array<Interval, 4> centre(const std::array<Interval, 4>& b) {
  std::array<Interval, 4> m;
  for (int i = 0; i < 4; ++i) m[i] = Interval(b[i].midpoint());
  return m;
}

bool in_ball(const std::array<Interval, 4>& b, double radius) {
  Interval s(0.0);
  for (const auto& x : b) s += sqr(Interval(x.upper()));
  return certainly_le(s, sqr(Interval(radius)));
}

struct Cell {
  std::array<Interval, 4> box;
  double key;  // lower bound of the sublevel function on the cell
  int depth;
  bool operator>(const Cell& o) const { return key > o.key; }
};

template <class Sublevel>
LevelResult best_first(const RegionConstants& c, const SearchBox& box, const OriginBall& ball, Sublevel sublevel,
                       const RegionOptions& o) {
  RoundingScope rounding;
  LevelResult r;
  const auto start = std::chrono::steady_clock::now();
  std::priority_queue<Cell, std::vector<Cell>, std::greater<Cell>> heap;
  std::array<Interval, 4> root;
  for (int i = 0; i < 4; ++i) root[i] = Interval(0.0, box.extent[i]);
  heap.push({root, sublevel(as_norms(root)).lower(), 0});
  while (!heap.empty()) {
    const Cell cell = heap.top();
    heap.pop();
    ++r.cells;
    const bool out_of_time = o.time_limit_seconds > 0 && (r.cells & 1023) == 0 &&
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
                                 o.time_limit_seconds;
    if (r.cells > o.max_cells || out_of_time) {
      r.level = std::fmax(cell.key, 0.0);
      r.limited_by = Limit::kBudget;
      r.budget_exhausted = true;
      return r;
    }
    int face = -1;
    for (int i = 0; i < 4; ++i)
      if (box.free[i] && cell.box[i].upper() >= box.extent[i]) face = i;
    const bool near_origin = in_ball(cell.box, ball.radius);
    const bool ell_unproven = !near_origin && !(ell(c, as_norms(cell.box)).upper() < 0.0);
    if (face < 0 && !ell_unproven) continue;  // resolved
    // Split the free axis that is widest relative to its extent.
    int axis = -1;
    double widest = 0;
    for (int i = 0; i < 4; ++i)
      if (box.free[i] && box.extent[i] > 0) {
        const double w = cell.box[i].width() / box.extent[i];
        if (w > widest) widest = w, axis = i;
      }
    // Stop at a cell only when the level could not grow much past it anyway: s varies by less
    // than 1 % on it and it holds a point that truly limits the level (on a face, or with l >= 0
    // proven at its centre). A cell where l >= 0 is merely not excluded is split further: where
    // s is flat (the velocities, when lambda_min(H) is small) a settled cell can be large.
    const Interval s = sublevel(as_norms(cell.box));
    const bool settled = s.upper() - s.lower() <= 1e-2 * std::fmax(std::fabs(s.lower()), 1e-12);
    const bool limiting = face >= 0 || !(ell(c, as_norms(centre(cell.box))).lower() < 0.0);
    if (axis < 0 || cell.depth >= o.max_depth || (settled && limiting)) {
      r.level = std::fmax(cell.key, 0.0);  // below 0: the region is empty
      r.limited_by = face >= 0 ? box.face[face] : (ball.radius <= 0 ? Limit::kOrigin : Limit::kEll);
      return r;
    }
    const double m = cell.box[axis].midpoint();
    for (const Interval& half : {Interval(cell.box[axis].lower(), m), Interval(m, cell.box[axis].upper())}) {
      Cell child = cell;
      child.box[axis] = half;
      child.depth = cell.depth + 1;
      child.key = std::fmax(cell.key, sublevel(as_norms(child.box)).lower());
      heap.push(child);
    }
  }
  r.level = kInf;  // not reached: cells on the faces are never resolved
  return r;
}

}  // namespace

SearchBox search_box(const RegionConstants& c, std::optional<Slice> slice, bool sound) {
  return make_box(c, free_axes(slice), sound);
}

LevelResult paper_level(const RegionConstants& c, Slice slice, const RegionOptions& o) {
  const XiCoefficients k = xi_paper_coefficients(c);
  return best_first(c, search_box(c, slice, false), origin_ball(c), [&k](const NormBox& n) { return xi(k, n); }, o);
}

double inner_level(const RegionConstants& c, const OriginBall& ball) {
  RoundingScope rounding;
  const double radius = std::fmin(ball.radius, std::fmin(c.passive_reach, c.active_reach));
  if (!(radius > 0) || !(c.lambda_min_H > 0)) return 0.0;
  const Interval a = c.alpha, h(c.lambda_max_H()), kg(c.k_g()), lam(c.lambda_min_H);
  Interval q = Interval(c.lambda_min_KPI) - sqr(a) * h - kg + a * Interval(c.lambda_min_KD);
  for (const auto& f : c.floors) q = min(q, Interval(f.K_s) - sqr(a) * h - kg + a * Interval(f.B_s));
  if (!(q.lower() > 0)) return 0.0;
  q = Interval::raw(q.lower(), q.lower());  // psi grows with q: its lower bound is what holds
  // {psi <= c} lies in {[x v] Q [x v]^T <= 2c} (x = ||x~||, v = ||xd||), Q = [[q + lam a^2,
  // -lam a], [-lam a, lam]], so x^2 + v^2 <= 2c / lambda_min(Q) < radius^2 for c below the value
  // returned; lambda_min(Q) = det / lambda_max >= det / trace, det = q lam (tight when lam << q).
  const Interval lambda_min_Q = q * lam / (q + lam * sqr(a) + lam);
  return std::fmax((sqr(Interval(radius)) * lambda_min_Q / Interval(2.0)).lower(), 0.0);
}

LevelResult sound_level(const RegionConstants& c, const RegionOptions& o) {
  const OriginBall ball = origin_ball(c);
  if (ball.radius <= 0) return {0.0, Limit::kOrigin, 0, false};
  LevelResult r = best_first(c, search_box(c, std::nullopt, true), ball, [&c](const NormBox& n) { return psi(c, n); }, o);
  // Both claims are rigorous on their own, so the larger one holds.
  r.inner = inner_level(c, ball);
  if (r.inner > r.level) r.level = r.inner, r.limited_by = Limit::kOriginBall;
  return r;
}

namespace {

Norms scaled(const Norms& d, double t) { return {d.xp * t, d.xa * t, d.vp * t, d.va * t}; }
NormBox point(const Norms& n) { return {n.xp, n.xa, n.vp, n.va}; }

// Along the ray t*d (xi increases with t): the largest t in [0, hi] with xi(t d) < level
// proven (inside = true), or the smallest with xi(t d) >= level proven (inside = false).
double along_ray(const XiCoefficients& k, const Norms& d, double level, double hi, bool inside) {
  RoundingScope rounding;
  auto is_inside = [&](double t) { return xi(k, point(scaled(d, t))).upper() < level; };
  auto is_outside = [&](double t) { return xi(k, point(scaled(d, t))).lower() >= level; };
  while (!is_outside(hi)) hi *= 2;
  double lo = 0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (inside ? is_inside(mid) : !is_outside(mid))
      lo = mid;
    else
      hi = mid;
  }
  return inside ? lo : hi;
}

}  // namespace

NormRectangle rectangle(const XiCoefficients& k, double level, const std::array<bool, 4>& free) {
  NormRectangle r;
  if (!(level > 0) || !std::isfinite(level)) return r;
  double* extent[4] = {&r.extent.xp, &r.extent.xa, &r.extent.vp, &r.extent.va};
  for (int i = 0; i < 4; ++i) {
    if (!free[i]) continue;
    Norms d{};
    double* di[4] = {&d.xp, &d.xa, &d.vp, &d.va};
    *di[i] = 1.0;
    *extent[i] = along_ray(k, d, level, 1.0, false);
  }
  // A little inside, so that norms enclosed from a state's coordinates still test inside.
  r.inscribed = scaled(r.extent, along_ray(k, r.extent, level, 1.0, true) * (1 - 1e-9));
  return r;
}

std::vector<std::array<double, 4>> ell_unproven_cells(const RegionConstants& c, Slice slice, double x_max,
                                                      double y_max, int depth) {
  RoundingScope rounding;
  const OriginBall ball = origin_ball(c);
  const bool active = slice == Slice::kActiveRest;
  std::vector<std::array<double, 4>> out;
  auto visit = [&](auto&& self, double x0, double x1, double y0, double y1, int d) -> void {
    std::array<Interval, 4> b{Interval(0.0), Interval(0.0), Interval(0.0), Interval(0.0)};
    b[active ? kXp : kXa] = Interval(x0, x1);
    b[active ? kVp : kVa] = Interval(y0, y1);
    if (in_ball(b, ball.radius) || ell(c, as_norms(b)).upper() < 0.0) return;
    if (d == depth) {
      out.push_back({x0, x1, y0, y1});
      return;
    }
    const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
    self(self, x0, xm, y0, ym, d + 1);
    self(self, xm, x1, y0, ym, d + 1);
    self(self, x0, xm, ym, y1, d + 1);
    self(self, xm, x1, ym, y1, d + 1);
  };
  visit(visit, 0.0, x_max, 0.0, y_max, 0);
  // Every emitted cell has the finest size: merge runs along x of one row into one rectangle.
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::tie(a[2], a[0]) < std::tie(b[2], b[0]);
  });
  std::vector<std::array<double, 4>> merged;
  for (const auto& cell : out)
    if (!merged.empty() && merged.back()[2] == cell[2] && merged.back()[1] == cell[0])
      merged.back()[1] = cell[1];
    else
      merged.push_back(cell);
  return merged;
}

double integral_term_from_zero_integrator(const RegionConstants& c, double norm_x_tilde_a) {
  RoundingScope rounding;
  const Interval a = c.alpha;
  const Interval a_tilde = Interval(norm_x_tilde_a) / a + Interval(c.max_norm_g) / Interval(c.lambda_min_KI);
  return (Interval(0.5) * a * Interval(c.lambda_max_KI) * sqr(a_tilde)).upper();
}

bool inside_region(const RegionResult& r, const Eigen::VectorXd& x_tilde, const Eigen::VectorXd& x_dot,
                   double integral_term) {
  RoundingScope rounding;
  return inside_region(r, x_tilde.cast<Interval>().eval(), x_dot.cast<Interval>().eval(), Interval(integral_term));
}

bool inside_region(const RegionResult& r, const IntervalVectorX& x_tilde, const IntervalVectorX& x_dot,
                   const Interval& integral_term, double* bound) {
  if (bound) *bound = std::numeric_limits<double>::infinity();
  if (!r.guaranteed) return false;
  const int np = r.n_passive;
  auto norm = [](const IntervalVectorX& v, int from, int count) {
    Interval s(0.0);
    for (int i = from; i < from + count; ++i) s += sqr(v[i]);
    return sqrt(s);
  };
  const int na = static_cast<int>(x_tilde.size()) - np;
  const NormBox n{norm(x_tilde, 0, np), norm(x_tilde, np, na), norm(x_dot, 0, np), norm(x_dot, np, na)};
  if (n.xp.upper() > r.constants.passive_reach || n.xa.upper() > r.constants.active_reach) return false;
  const double upper = (xi(r.xi_sound, n) + integral_term).upper();
  if (bound) *bound = upper;
  return upper < r.sound.level;
}

namespace {

Interval eigen_range(const IntervalMatrixX& m) {
  const EigenvalueBounds b = symmetric_eigenvalue_bounds(symmetric_part(m), 30);
  return Interval::raw(b.min_lower, b.max_upper);
}

// The largest ||x~_p|| that keeps x_p* + x~_p in the passive box for every equilibrium x_p*:
// the equilibria lie in the leaves of k_x's cover that were not excluded (and within k_x of 0),
// so per coordinate x_p* is in their hull; |x~_p,i| <= ||x~_p|| must fit between it and the box.
double passive_reach(const RobotModel& robot, const CertifiedConstant& k_x) {
  const int np = robot.n_passive;
  std::vector<double> lo(np, kInf), hi(np, -kInf);
  bnb::for_each_leaf(k_x.cover, [&](const bnb::Box& leaf, double bound) {
    if (bound == -kInf) return;
    for (int i = 0; i < np; ++i) lo[i] = std::fmin(lo[i], leaf[i].lower()), hi[i] = std::fmax(hi[i], leaf[i].upper());
  });
  double reach = kInf;
  for (int i = 0; i < np; ++i) {
    const Interval& r = robot.coordinates[i].range;
    const double e_lo = std::fmax(lo[i], -k_x.upper), e_hi = std::fmin(hi[i], k_x.upper);
    if (e_lo > e_hi) continue;  // no equilibrium at all along this coordinate's leaves
    reach = std::fmin(reach, std::fmin((Interval(r.upper()) - Interval(e_hi)).lower(),
                                       (Interval(e_lo) - Interval(r.lower())).lower()));
  }
  return std::fmax(reach, 0.0);
}

}  // namespace

RegionConstants region_constants(const RobotModel& robot, const Gains& gains, const Interval& alpha,
                                 const ConstantsReport& report, const ConstantsOptions& constants_options,
                                 int floor_count) {
  RegionConstants c;
  {
    RoundingScope rounding;
    using enum ConstantId;
    auto up = [&](ConstantId id) { return report.get(id).upper; };
    c.conditions = condition_constants(report);
    c.alpha = alpha;
    c.lambda_min_H = report.get(kLambdaMinH).lower;
    c.max_norm_g = up(kMaxNormG);
    c.k_C = up(kKC);
    c.k_B = up(kKB);
    const Interval kpi = eigen_range(gains.K_P - gains.K_I / alpha), kd = eigen_range(gains.K_D),
                   ki = eigen_range(gains.K_I);
    c.lambda_max_K = std::fmax(up(kMaxLambdaMaxKs), kpi.upper());
    c.lambda_max_B = std::fmax(up(kMaxLambdaMaxBs), kd.upper());
    c.lambda_min_KPI = kpi.lower();
    c.lambda_min_KD = kd.lower();
    c.lambda_min_KI = ki.lower();
    c.lambda_max_KI = ki.upper();
    const auto& gv = robot.rigid.gravity;
    const Interval g = sqrt(sqr(gv[0]) + sqr(gv[1]) + sqr(gv[2]));
    c.m_tot_g = (robot.total_mass * g).upper();
    c.passive_reach = passive_reach(robot, report.get(kKx));
    for (int i = robot.n_passive; i < robot.nq(); ++i) {
      const Coordinate& co = robot.coordinates[i];
      if (!co.periodic()) c.active_reach = std::fmin(c.active_reach, ((co.range.upper() - Interval(co.range.lower())) / Interval(2.0)).lower());
    }
  }
  // Floors: the constants' own ball ||x_p|| <= k_x, then balls reaching the passive domain's edge.
  using enum ConstantId;
  c.floors.push_back({c.k_x(), report.get(kMinLambdaMinKs).lower, report.get(kMinLambdaMinBs).lower});
  for (int j = 1; j <= floor_count; ++j) {
    const double radius = next_up(next_up(c.k_x() + (j == floor_count ? c.passive_reach : c.passive_reach * j / floor_count)));
    const double K = certify_constant(robot, kMinLambdaMinKs, constants_options, radius).lower;
    const double B = certify_constant(robot, kMinLambdaMinBs, constants_options, radius).lower;
    c.floors.push_back({radius, std::fmin(K, c.floors.back().K_s), std::fmin(B, c.floors.back().B_s)});
  }
  return c;
}

RegionResult compute_region(const RobotModel& robot, const Gains& gains, const Interval& alpha,
                            const ConstantsReport& report, const ConstantsOptions& constants_options,
                            const std::vector<Slice>& slices, const RegionOptions& options) {
  RegionResult r;
  r.model = robot.model_file.string();
  r.gains = gains.file.string();
  r.n_passive = robot.n_passive;
  r.constants = region_constants(robot, gains, alpha, report, constants_options);
  const ConditionConstants& cc = r.constants.conditions;
  r.verdict = verdict_of(evaluate_conditions(cc, gains, alpha));
  r.xi_paper = xi_paper_coefficients(r.constants);
  r.xi_sound = xi_sound_coefficients(r.constants);
  r.origin = origin_ball(r.constants);
  r.sound = sound_level(r.constants, options);
  r.integrator_from_zero = integral_term_from_zero_integrator(r.constants, 0.0);
  if (r.verdict != Verdict::kCertified)
    r.why_not = std::string("the gains are ") + (r.verdict == Verdict::kNotCertified ? "not certified" : "inconclusive") +
                " (fbverify --certify says which condition): no region is guaranteed";
  else if (!cc.complete)
    r.why_not = "not proven: " + cc.missing;
  else if (r.origin.radius <= 0)
    r.why_not = "l is not proven negative definite near the origin";
  else if (!(r.constants.lambda_min_H > 0))
    r.why_not = "lambda_min(H) is not proven positive (lower bound " + std::to_string(r.constants.lambda_min_H) +
                "): psi cannot bound the velocities, so no sublevel set of V is proven bounded; raise --time-limit";
  else if (!(r.sound.level > 0))
    r.why_not = "the sound level is 0";
  r.guaranteed = r.why_not.empty();
  for (Slice s : slices) {
    SliceRegion sr;
    sr.slice = s;
    sr.paper = paper_level(r.constants, s, options);
    sr.paper_rectangle = rectangle(r.xi_paper, sr.paper.level, free_axes(s));
    sr.sound_rectangle = rectangle(r.xi_sound, r.sound.level, free_axes(s));
    r.slices.push_back(sr);
  }
  return r;
}

double active_target_margin(const RegionResult& r) {
  return rectangle(r.xi_sound, r.sound.level, {false, true, false, false}).extent.xa;
}

}  // namespace fbv
