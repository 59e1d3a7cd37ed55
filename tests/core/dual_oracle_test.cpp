// Exact oracle for fbv::Dual<Interval, N> gradients. Random compound functions of 3 variables
// (+ - * /, mixed operations with constants, sqr, pow, sqrt, exp, log, sin, cos, tan, abs, min,
// max) are evaluated once on a random box with Dual<Interval, 3> and Dual<Interval, Dynamic>;
// at 10^6 random points of the boxes the value and the gradient are evaluated independently by
// MPFI forward differentiation (80 bits, re-decided at 320 bits if not clearly inside), and must
// lie in the box results. At kinks hit exactly (abs at 0, min/max at ties; the sampler puts
// points there on purpose) the value is checked there and the gradient at two differentiable
// points just beside the kink on either side, so the whole Clarke gradient (the convex hull of
// the one-sided gradients) must be enclosed. Points where the function is undefined
// (log/sqrt/division/pole) are skipped.
#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "fbv/core/dual.hpp"
#include "oracle.hpp"

namespace oracle {
namespace {

constexpr int kVars = 3;
constexpr std::size_t kPoints = 1'000'000;
constexpr int kPointsPerBox = 50;
constexpr mpfr_prec_t kFastPrec = 80, kSlowPrec = 320;

using D3 = fbv::Dual<Interval, kVars>;
using DX = fbv::Dual<Interval, Eigen::Dynamic>;

// ---- random expressions ------------------------------------------------------------------

enum class Op {
  kVar, kConst, kAdd, kSub, kMul, kDiv, kNeg, kAddC, kMulC, kDivC, kCSub, kCDiv,
  kSqr, kPow, kSqrt, kExp, kLog, kSin, kCos, kTan, kAbs, kMin, kMax
};

struct Node {
  Op op;
  int a = -1, b = -1;  // operands (earlier nodes)
  int n = 0;           // variable index or exponent
  double c = 0.0;      // constant
};

struct Expr {
  std::vector<Node> nodes;  // operands before users; the last node is the function
  int add(Node n) {
    nodes.push_back(n);
    return static_cast<int>(nodes.size()) - 1;
  }
  std::string text(int i) const {
    static const char* names[] = {"x", "c", "+", "-", "*", "/", "neg", "+c", "*c", "/c", "c-",
                                  "c/", "sqr", "pow", "sqrt", "exp", "log", "sin", "cos", "tan",
                                  "abs", "min", "max"};
    const Node& d = nodes[i];
    if (d.op == Op::kVar) return "x" + std::to_string(d.n);
    if (d.op == Op::kConst) return hex(d.c);
    std::string s = std::string(names[static_cast<int>(d.op)]) + "(" + text(d.a);
    if (d.b >= 0) s += ", " + text(d.b);
    if (d.op == Op::kPow) s += ", " + std::to_string(d.n);
    if (d.op >= Op::kAddC && d.op <= Op::kCDiv) s += ", " + hex(d.c);
    return s + ")";
  }
  std::string text() const { return text(static_cast<int>(nodes.size()) - 1); }
};

double constant(Gen& g) {
  static constexpr double v[] = {0.5, 2.0, -1.0, 3.25, 0.1, -0.75, 10.0, 1e-3};
  return g.chance(0.5) ? v[g.integer(0, 7)] : g.uniform(-3.0, 3.0);
}

int grow(Expr& e, Gen& g, int depth, bool always_safe = false);

// arg^2 + c or |arg| + c with c > 0: keeps log, sqrt, division and negative powers defined.
int positive(Expr& e, Gen& g, int depth, bool always_safe) {
  const int t = grow(e, g, depth, always_safe);
  const int s = e.add({g.chance(0.5) ? Op::kSqr : Op::kAbs, t});
  return e.add({Op::kAddC, s, -1, 0, g.uniform(0.25, 2.0)});
}

// always_safe: every log, sqrt, division, negative power and tan argument is kept in its domain
// over the whole box, so the function is smooth there except at the kinks of abs, min and max.
int grow(Expr& e, Gen& g, int depth, bool always_safe) {
  if (depth == 0 || g.chance(0.2)) {
    if (g.chance(0.8)) return e.add({Op::kVar, -1, -1, g.integer(0, kVars - 1)});
    return e.add({Op::kConst, -1, -1, 0, constant(g)});
  }
  const bool safe = always_safe || g.chance(0.7);
  const auto sub = [&] { return grow(e, g, depth - 1, always_safe); };
  const auto pos = [&] { return positive(e, g, depth - 1, always_safe); };
  switch (g.integer(0, 21)) {
    case 0:
    case 1: return e.add({Op::kAdd, sub(), sub()});
    case 2: return e.add({Op::kSub, sub(), sub()});
    case 3:
    case 4: return e.add({Op::kMul, sub(), sub()});
    case 5: {
      const int a = sub();
      return e.add({Op::kDiv, a, safe ? pos() : sub()});
    }
    case 6: return e.add({Op::kNeg, sub()});
    case 7: {
      static constexpr Op mixed[] = {Op::kAddC, Op::kMulC, Op::kDivC, Op::kCSub, Op::kCDiv};
      const Op op = mixed[g.integer(0, 4)];
      const int a = op == Op::kCDiv && safe ? pos() : sub();
      double c = constant(g);
      if (op == Op::kDivC && c == 0.0) c = 2.0;
      return e.add({op, a, -1, 0, c});
    }
    case 8: return e.add({Op::kSqr, sub()});
    case 9: {
      static constexpr int exps[] = {-3, -2, -1, 0, 1, 2, 3, 4, 5};
      const int n = exps[g.integer(0, 8)];
      const int a = n < 0 && safe ? pos() : sub();
      return e.add({Op::kPow, a, -1, n});
    }
    case 10: return e.add({Op::kSqrt, safe ? pos() : sub()});
    case 11: return e.add({Op::kExp, sub()});
    case 12: return e.add({Op::kLog, safe ? pos() : sub()});
    case 13: return e.add({Op::kSin, sub()});
    case 14: return e.add({Op::kCos, sub()});
    case 15: {  // tan(0.3 sin(.)) stays away from poles
      int a = sub();
      if (safe) a = e.add({Op::kMulC, e.add({Op::kSin, a}), -1, 0, 0.3});
      return e.add({Op::kTan, a});
    }
    case 16:
    case 17: return e.add({Op::kAbs, sub()});
    case 18:
    case 19: return e.add({Op::kMin, sub(), sub()});
    default: return e.add({Op::kMax, sub(), sub()});
  }
}

Expr random_expr(Gen& g, bool always_safe = false) {
  Expr e;
  grow(e, g, g.integer(1, 4), always_safe);
  return e;
}

// ---- fbverify's evaluation (generic over the Dual type) -----------------------------------

template <class D>
D evaluate(const Expr& e, const std::array<D, kVars>& x) {
  std::vector<D> v;
  v.reserve(e.nodes.size());
  for (const Node& d : e.nodes) {
    const auto& a = d.a >= 0 ? v[d.a] : x[0];
    const auto& b = d.b >= 0 ? v[d.b] : x[0];
    const Interval c(d.c);
    switch (d.op) {
      case Op::kVar: v.push_back(x[d.n]); break;
      case Op::kConst: v.push_back(D(c)); break;
      case Op::kAdd: v.push_back(a + b); break;
      case Op::kSub: v.push_back(a - b); break;
      case Op::kMul: v.push_back(a * b); break;
      case Op::kDiv: v.push_back(a / b); break;
      case Op::kNeg: v.push_back(-a); break;
      case Op::kAddC: v.push_back(a + c); break;
      case Op::kMulC: v.push_back(c * a); break;
      case Op::kDivC: v.push_back(a / c); break;
      case Op::kCSub: v.push_back(c - a); break;
      case Op::kCDiv: v.push_back(c / a); break;
      case Op::kSqr: v.push_back(fbv::sqr(a)); break;
      case Op::kPow: v.push_back(fbv::pow(a, d.n)); break;
      case Op::kSqrt: v.push_back(fbv::sqrt(a)); break;
      case Op::kExp: v.push_back(fbv::exp(a)); break;
      case Op::kLog: v.push_back(fbv::log(a)); break;
      case Op::kSin: v.push_back(fbv::sin(a)); break;
      case Op::kCos: v.push_back(fbv::cos(a)); break;
      case Op::kTan: v.push_back(fbv::tan(a)); break;
      case Op::kAbs: v.push_back(fbv::abs(a)); break;
      case Op::kMin: v.push_back(fbv::min(a, b)); break;
      case Op::kMax: v.push_back(fbv::max(a, b)); break;
    }
  }
  return v.back();
}

// Value and gradient bounds (an empty dynamic gradient is zero), pinned (see settle()).
struct BoxResult {
  Interval value;
  std::array<Interval, kVars> grad;
};

template <class D>
BoxResult box_result(const D& f) {
  BoxResult r{settle(f.value()), {}};
  for (int i = 0; i < kVars; ++i)
    r.grad[i] = settle(f.gradient().size() == 0 ? Interval(0.0) : f.gradient()[i]);
  return r;
}

BoxResult evaluate_on(const Expr& e, const std::array<Interval, kVars>& box, bool dynamic) {
  if (dynamic) {
    std::array<DX, kVars> x;
    for (int i = 0; i < kVars; ++i) x[i] = DX::variable(box[i], i, kVars);
    return box_result(evaluate(e, x));
  }
  std::array<D3, kVars> x;
  for (int i = 0; i < kVars; ++i) x[i] = D3::variable(box[i], i);
  return box_result(evaluate(e, x));
}

// ---- MPFI forward differentiation at a point ----------------------------------------------

struct RefNode {
  Range v;
  std::array<Range, kVars> d;
  explicit RefNode(mpfr_prec_t p) : v(p), d{Range(p), Range(p), Range(p)} {}
};

class Reference {
 public:
  explicit Reference(mpfr_prec_t p) : prec_(p), t_(p), u_(p) {}

  // Evaluates e at the point p; false where e (or its derivative) is undefined there.
  bool evaluate(const Expr& e, const std::array<double, kVars>& p) {
    while (nodes_.size() < e.nodes.size()) nodes_.emplace_back(std::make_unique<RefNode>(prec_));
    kinked_ = false;
    for (std::size_t i = 0; i < e.nodes.size(); ++i)
      if (!step(e.nodes[i], *nodes_[i], p)) return false;
    root_ = nodes_[e.nodes.size() - 1].get();
    return true;
  }
  const RefNode& root() const { return *root_; }
  bool kinked() const { return kinked_; }  // a kink was hit exactly (Clarke hull used)

 private:
  void zero_gradient(RefNode& r) {
    for (auto& di : r.d) mpfi_set_si(di, 0);
  }
  // out = x^n for an integer n (repeated multiplication, reciprocal for n < 0).
  bool ipow(mpfi_ptr out, mpfi_srcptr x, int n) {
    mpfi_set_si(out, 1);
    for (int k = 0; k < std::abs(n); ++k) mpfi_mul(out, out, x);
    if (n < 0) {
      if (mpfi_has_zero(out)) return false;
      mpfi_inv(out, out);
    }
    return true;
  }
  // d = da * f'  for a unary f with derivative value f'.
  void chain(RefNode& r, const RefNode& a, mpfi_srcptr df) {
    for (int i = 0; i < kVars; ++i) mpfi_mul(r.d[i], a.d[i], df);
  }
  void copy(RefNode& r, const RefNode& a, bool negate) {
    (negate ? mpfi_neg : mpfi_set)(r.v, a.v);
    for (int i = 0; i < kVars; ++i) (negate ? mpfi_neg : mpfi_set)(r.d[i], a.d[i]);
  }
  void set_const(mpfi_ptr t, double c) { mpfi_set_d(t, c); }

  bool step(const Node& n, RefNode& r, const std::array<double, kVars>& p) {
    RefNode* a = n.a >= 0 ? nodes_[n.a].get() : nullptr;
    RefNode* b = n.b >= 0 ? nodes_[n.b].get() : nullptr;
    switch (n.op) {
      case Op::kVar:
        mpfi_set_d(r.v, p[n.n]);
        zero_gradient(r);
        mpfi_set_si(r.d[n.n], 1);
        return true;
      case Op::kConst:
        mpfi_set_d(r.v, n.c);
        zero_gradient(r);
        return true;
      case Op::kAdd:
      case Op::kSub: {
        const auto f = n.op == Op::kAdd ? mpfi_add : mpfi_sub;
        f(r.v, a->v, b->v);
        for (int i = 0; i < kVars; ++i) f(r.d[i], a->d[i], b->d[i]);
        return true;
      }
      case Op::kMul:
        mpfi_mul(r.v, a->v, b->v);
        for (int i = 0; i < kVars; ++i) {
          mpfi_mul(t_, a->d[i], b->v);
          mpfi_mul(u_, b->d[i], a->v);
          mpfi_add(r.d[i], t_, u_);
        }
        return true;
      case Op::kDiv:  // (da b - a db) / b^2
        if (mpfi_has_zero(b->v)) return false;
        mpfi_div(r.v, a->v, b->v);
        for (int i = 0; i < kVars; ++i) {
          mpfi_mul(t_, a->d[i], b->v);
          mpfi_mul(u_, b->d[i], a->v);
          mpfi_sub(t_, t_, u_);
          mpfi_sqr(u_, b->v);
          mpfi_div(r.d[i], t_, u_);
        }
        return true;
      case Op::kNeg: copy(r, *a, true); return true;
      case Op::kAddC:
        mpfi_add_d(r.v, a->v, n.c);
        for (int i = 0; i < kVars; ++i) mpfi_set(r.d[i], a->d[i]);
        return true;
      case Op::kMulC:
        mpfi_mul_d(r.v, a->v, n.c);
        for (int i = 0; i < kVars; ++i) mpfi_mul_d(r.d[i], a->d[i], n.c);
        return true;
      case Op::kDivC:
        mpfi_div_d(r.v, a->v, n.c);
        for (int i = 0; i < kVars; ++i) mpfi_div_d(r.d[i], a->d[i], n.c);
        return true;
      case Op::kCSub:
        mpfi_d_sub(r.v, n.c, a->v);
        for (int i = 0; i < kVars; ++i) mpfi_neg(r.d[i], a->d[i]);
        return true;
      case Op::kCDiv:  // c / a, derivative -c da / a^2
        if (mpfi_has_zero(a->v)) return false;
        mpfi_d_div(r.v, n.c, a->v);
        mpfi_sqr(t_, a->v);
        mpfi_d_div(t_, -n.c, t_);
        chain(r, *a, t_);
        return true;
      case Op::kSqr:
        mpfi_sqr(r.v, a->v);
        mpfi_mul_si(t_, a->v, 2);
        chain(r, *a, t_);
        return true;
      case Op::kPow:
        if (n.n == 0) {
          mpfi_set_si(r.v, 1);
          zero_gradient(r);
          return true;
        }
        if (!ipow(r.v, a->v, n.n) || !ipow(t_, a->v, n.n - 1)) return false;
        mpfi_mul_si(t_, t_, n.n);
        chain(r, *a, t_);
        return true;
      case Op::kSqrt:
        if (!mpfi_is_strictly_pos(a->v)) return false;  // derivative unbounded at 0
        mpfi_sqrt(r.v, a->v);
        mpfi_mul_si(t_, r.v, 2);
        mpfi_inv(t_, t_);
        chain(r, *a, t_);
        return true;
      case Op::kExp:
        mpfi_exp(r.v, a->v);
        chain(r, *a, r.v);
        return true;
      case Op::kLog:
        if (!mpfi_is_strictly_pos(a->v)) return false;
        mpfi_log(r.v, a->v);
        mpfi_inv(t_, a->v);
        chain(r, *a, t_);
        return true;
      case Op::kSin:
        mpfi_sin(r.v, a->v);
        mpfi_cos(t_, a->v);
        chain(r, *a, t_);
        return true;
      case Op::kCos:
        mpfi_cos(r.v, a->v);
        mpfi_sin(t_, a->v);
        mpfi_neg(t_, t_);
        chain(r, *a, t_);
        return true;
      case Op::kTan:
        mpfi_tan(r.v, a->v);
        if (!mpfi_bounded_p(r.v)) return false;  // at (or indistinguishable from) a pole
        mpfi_sqr(t_, r.v);
        mpfi_add_si(t_, t_, 1);
        chain(r, *a, t_);
        return true;
      case Op::kAbs:
        if (!mpfi_has_zero(a->v)) {
          copy(r, *a, mpfi_is_strictly_neg(a->v));
          return true;
        }
        // Kink: the chain-rule set {s da : s in [-1, 1]}, componentwise [-|da|, |da|] (not
        // checked: the gradient is checked beside kinks, see check_duals).
        kinked_ = true;
        mpfi_abs(r.v, a->v);
        for (int i = 0; i < kVars; ++i) {
          mpfi_mag(t_.hi(), a->d[i]);
          mpfr_neg(t_.lo(), t_.hi(), MPFR_RNDD);
          mpfi_set(r.d[i], t_);
        }
        return true;
      case Op::kMin:
      case Op::kMax: {
        const bool is_min = n.op == Op::kMin;
        if (mpfr_cmp(a->v.hi(), b->v.lo()) < 0) {  // a < b
          copy(r, is_min ? *a : *b, false);
          return true;
        }
        if (mpfr_cmp(b->v.hi(), a->v.lo()) < 0) {  // b < a
          copy(r, is_min ? *b : *a, false);
          return true;
        }
        // Tie (kink): value min/max of the enclosures, gradient the hull of both (unchecked).
        kinked_ = true;
        const auto pick = is_min ? mpfr_min : mpfr_max;
        pick(t_.lo(), a->v.lo(), b->v.lo(), MPFR_RNDD);
        pick(t_.hi(), a->v.hi(), b->v.hi(), MPFR_RNDU);
        mpfi_set(r.v, t_);
        for (int i = 0; i < kVars; ++i) mpfi_union(r.d[i], a->d[i], b->d[i]);
        return true;
      }
    }
    return false;
  }

  mpfr_prec_t prec_;
  Range t_, u_;
  std::vector<std::unique_ptr<RefNode>> nodes_;
  const RefNode* root_ = nullptr;
  bool kinked_ = false;
};

// ---- the check -------------------------------------------------------------------------------

Interval coordinate(Gen& g) {
  switch (g.integer(0, 5)) {
    case 0: return Interval(-g.uniform(0.01, 2.0), g.uniform(0.01, 2.0));  // straddles 0
    case 1: return Interval(-std::exp2(-g.integer(5, 40)), std::exp2(-g.integer(5, 40)));
    default: {
      const double c = g.uniform(-3.0, 3.0), w = std::exp2(g.uniform(-30.0, 0.0));
      return Interval(c - w, c + w);
    }
  }
}

bool contained(const Reference& ref, const BoxResult& r, bool gradient) {
  if (!inside(ref.root().v, r.value)) return false;
  for (int i = 0; gradient && i < kVars; ++i)
    if (!inside(ref.root().d[i], r.grad[i])) return false;
  return true;
}

std::string describe(const Reference& ref, const BoxResult& r) {
  std::string s = "\n    value fbv " + hex(r.value) + " exact " + hex(ref.root().v);
  for (int i = 0; i < kVars; ++i)
    s += "\n    d/dx" + std::to_string(i) + " fbv " + hex(r.grad[i]) + " exact " + hex(ref.root().d[i]);
  return s;
}

// One case = one random expression on one random box, kPointsPerBox points.
void check_duals(Gen& g, std::size_t n, Stats& s) {
  Reference fast(kFastPrec), slow(kSlowPrec);
  std::size_t done = 0;
  while (done < n) {
    Expr e;
    std::array<Interval, kVars> box;
    nearest([&] {
      e = random_expr(g);
      for (auto& b : box) b = coordinate(g);
    });
    const BoxResult on_box[2] = {evaluate_on(e, box, false), evaluate_on(e, box, true)};
    for (const auto& r : on_box) {
      s.result(r.value);
      for (const auto& gi : r.grad) s.result(gi);
    }
    const int points = static_cast<int>(std::min<std::size_t>(kPointsPerBox, n - done));
    for (int k = 0; k < points; ++k) {
      std::array<double, kVars> p;
      nearest([&] {
        for (int i = 0; i < kVars; ++i) {
          p[i] = g.interior(box[i]);
          if (box[i].lower() < 0.0 && box[i].upper() > 0.0 && g.chance(0.15)) p[i] = 0.0;  // abs kink
        }
        if (g.chance(0.1) && box[1].lower() < p[0] && p[0] < box[1].upper()) p[1] = p[0];  // ties
        if (g.chance(0.1) && box[2].lower() < p[1] && p[1] < box[2].upper()) p[2] = p[1];
      });
      ++s.cases;
      nearest([&] {
        // One decision per Dual type: value (and gradient) at q inside the box results,
        // decided at 80 bits and, if not clearly inside, at 320 bits.
        const auto decide = [&](const std::array<double, kVars>& q, bool gradient) {
          for (int which = 0; which < 2; ++which) {
            ++s.checks;
            if (contained(fast, on_box[which], gradient)) continue;
            if (slow.evaluate(e, q) && contained(slow, on_box[which], gradient && !slow.kinked()))
              continue;
            s.violation(std::string("Dual<Interval, ") + (which ? "Dynamic" : "3") + "> f = " +
                        e.text() + " on " + hex(box[0]) + " x " + hex(box[1]) + " x " +
                        hex(box[2]) + " at (" + hex(q[0]) + ", " + hex(q[1]) + ", " + hex(q[2]) +
                        ")" + (gradient ? "" : " (value)") + describe(slow, on_box[which]));
          }
        };
        if (!fast.evaluate(e, p)) return;  // undefined at p
        if (!fast.kinked()) {
          decide(p, true);
          return;
        }
        // A kink hit exactly: the value here, the gradient at differentiable points just beside
        // it on either side. Clarke's gradient is the convex hull of such limits, so a gradient
        // enclosure missing part of it misses one of them. (The chain rule applied to kinks
        // gives only a superset of Clarke's gradient, which need not be enclosed.)
        decide(p, false);
        std::array<double, kVars> dir;
        for (int i = 0; i < kVars; ++i)
          dir[i] = g.random_sign((box[i].upper() - box[i].lower()) * 0x1p-24 * (1.0 + g.unit()));
        for (double side : {1.0, -1.0}) {
          std::array<double, kVars> q;
          bool interior = true;
          for (int i = 0; i < kVars; ++i) {
            q[i] = p[i] + side * dir[i];
            interior = interior && box[i].lower() < q[i] && q[i] < box[i].upper();
          }
          if (interior && fast.evaluate(e, q) && !fast.kinked()) decide(q, true);
        }
      });
      // At the first point also the degenerate box {p}: enclosure, and (tightness sanity, an
      // implementation returning "entire" fails here) a narrow gradient where the function is
      // tame at p: moderate coordinates, value and gradient, no kink.
      if (k == 0) {
        const std::array<Interval, kVars> point_box{Interval(p[0]), Interval(p[1]), Interval(p[2])};
        const BoxResult r = evaluate_on(e, point_box, false);
        nearest([&] {
          if (!fast.evaluate(e, p) || fast.kinked()) return;
          ++s.checks;
          if (!contained(fast, r, true) && !(slow.evaluate(e, p) && contained(slow, r, true)))
            s.violation("Dual<Interval, 3> f = " + e.text() + " on the point box (" + hex(p[0]) +
                        ", " + hex(p[1]) + ", " + hex(p[2]) + ")" + describe(slow, r));
          const auto moderate = [](mpfi_srcptr v) {
            return mpfi_bounded_p(v) && (mpfi_is_zero(v) || mpfr_get_exp(&v->right) <= 30 ||
                                         mpfr_get_exp(&v->left) <= 30);
          };
          bool tame = moderate(fast.root().v);
          for (int i = 0; i < kVars; ++i)
            tame = tame && moderate(fast.root().d[i]) &&
                   (p[i] == 0.0 || (std::fabs(p[i]) >= 0x1p-20 && std::fabs(p[i]) <= 0x1p20));
          // Known looseness, not checked: Boost's pow([0, 0], 0) is "entire" (0^0), so the
          // derivative of pow(x, 1) = 1 * x^0 is entire where x is exactly 0.
          for (const Node& d : e.nodes) tame = tame && !(d.op == Op::kPow && (d.n == 0 || d.n == 1));
          if (!tame) return;
          for (int i = 0; i < kVars; ++i) {
            const Interval& gi = r.grad[i];
            if (!(gi.is_finite() && gi.upper() - gi.lower() <= 0x1p-20 * (1.0 + gi.magnitude()))) {
              ++s.loose;
              s.note("WIDE gradient on a point box: f = " + e.text() + " d/dx" + std::to_string(i) +
                     " = " + hex(gi) + " at (" + hex(p[0]) + ", " + hex(p[1]) + ", " + hex(p[2]) + ")");
            }
          }
        });
      }
    }
    done += points;
  }
}

// ---- nested duals: second derivatives ------------------------------------------------------
// Dual<Dual<Interval, 3>, 3> seeded on the same variables twice (as k_K, k_B and the
// second-order forms use it) encloses, over a box, f, its gradient (from each seed) and its
// Hessian. The first two are checked against MPFI at sampled points; the Hessian by the mean
// value theorem: for p, q in the box differing in coordinate l only, (d_k f(q) - d_k f(p)) /
// (q_l - p_l) is d2f/dx_k dx_l at a point of the segment, so it must lie in the enclosure.
// Expressions are generated always-safe (smooth but at the kinks of abs, min, max), so a
// segment that crosses a kink is exactly where the enclosure must be unbounded.

using DD = fbv::Dual<D3, kVars>;

struct NestedResult {
  Interval value;
  std::array<Interval, kVars> inner, outer;
  std::array<std::array<Interval, kVars>, kVars> second;  // [k][l]: d/dx_k (outer) of d/dx_l (inner)
};

NestedResult nested_on(const Expr& e, const std::array<Interval, kVars>& box) {
  std::array<DD, kVars> x;
  for (int i = 0; i < kVars; ++i) x[i] = DD::variable(D3::variable(box[i], i), i);
  const DD f = evaluate(e, x);
  NestedResult r;
  r.value = settle(f.value().value());
  for (int i = 0; i < kVars; ++i) {
    r.inner[i] = settle(f.value().gradient()[i]);
    r.outer[i] = settle(f.gradient()[i].value());
    for (int l = 0; l < kVars; ++l) r.second[i][l] = settle(f.gradient()[i].gradient()[l]);
  }
  return r;
}

void check_nested_duals(Gen& g, std::size_t n, Stats& s) {
  Reference fast_p(kFastPrec), fast_q(kFastPrec), slow_p(kSlowPrec), slow_q(kSlowPrec);
  Range quotient(kSlowPrec), step(kSlowPrec);
  std::size_t done = 0;
  while (done < n) {
    Expr e;
    std::array<Interval, kVars> box;
    nearest([&] {
      e = random_expr(g, true);
      for (auto& b : box) b = coordinate(g);
    });
    const NestedResult r = nested_on(e, box);
    s.result(r.value);
    const int points = static_cast<int>(std::min<std::size_t>(kPointsPerBox / 5, n - done));
    for (int k = 0; k < points; ++k) {
      ++s.cases;
      nearest([&] {
        std::array<double, kVars> p, q;
        for (int i = 0; i < kVars; ++i) p[i] = g.interior(box[i]);
        const int l = g.integer(0, kVars - 1);
        q = p;
        // A step of at least 2^-30 of the side, so that the 320-bit quotient stays sharp.
        const double lo = box[l].lower(), hi = box[l].upper(), u = g.unit();
        q[l] = std::clamp(lo * (1 - u) + hi * u, lo, hi);
        if (!(std::fabs(q[l] - p[l]) >= 0x1p-30 * (hi - lo)) || !fast_p.evaluate(e, p) || fast_p.kinked()) return;
        // First order, both seeds (the slow reference re-decides what is not clearly inside).
        const BoxResult inner{r.value, r.inner}, outer{r.value, r.outer};
        for (const BoxResult* b : {&inner, &outer}) {
          ++s.checks;
          if (!contained(fast_p, *b, true) && !(slow_p.evaluate(e, p) && contained(slow_p, *b, true)))
            s.violation("nested dual f = " + e.text() + " at (" + hex(p[0]) + ", " + hex(p[1]) + ", " + hex(p[2]) +
                        ")" + describe(slow_p, *b));
        }
        if (!fast_q.evaluate(e, q) || fast_q.kinked()) return;
        // Second order: the mean-value quotient along l, at 320 bits.
        if (!slow_p.evaluate(e, p) || !slow_q.evaluate(e, q)) return;
        mpfi_set_d(step, q[l]);
        mpfi_sub_d(step, step, p[l]);
        for (int kk = 0; kk < kVars; ++kk) {
          ++s.checks;
          mpfi_sub(quotient, slow_q.root().d[kk], slow_p.root().d[kk]);
          mpfi_div(quotient, quotient, step);
          // The quotient of two enclosures is itself an enclosure a few 2^-300 wide, so only a
          // quotient certainly outside is a violation (an exact zero Hessian entry would
          // otherwise be a false alarm).
          if (mpfr_cmp_d(quotient.hi(), r.second[kk][l].lower()) < 0 || mpfr_cmp_d(quotient.lo(), r.second[kk][l].upper()) > 0)
            s.violation("nested dual d2f/dx" + std::to_string(kk) + "dx" + std::to_string(l) + ", f = " + e.text() +
                        " on " + hex(box[0]) + " x " + hex(box[1]) + " x " + hex(box[2]) + ": enclosure " +
                        hex(r.second[kk][l]) + ", mean-value quotient " + hex(quotient));
        }
      });
    }
    done += points;
  }
}

}  // namespace

std::vector<NamedCheck> dual_checks() { return {{"dual", check_duals}, {"nested dual", check_nested_duals}}; }

TEST(IntervalDualOracle, RandomCompoundFunctions) {
  expect_clean("dual gradients", run_chunks(0x4001, kPoints, check_duals, 10000), kPoints);
}

TEST(IntervalDualOracle, NestedDualsEncloseSecondDerivatives) {
  constexpr std::size_t kNestedPoints = 200'000;
  expect_clean("nested dual second derivatives", run_chunks(0x4002, kNestedPoints, check_nested_duals, 5000), kNestedPoints);
}

// The reported unsoundness: on Dual<Dual<Interval>> abs, min and max picked a branch whenever
// the value was *possibly* negative (or smaller), so d|x|/dx over [-1, 2] came out as -1.
TEST(IntervalDualOracle, NestedKinksTakeTheHullAndAnUnboundedSecondDerivative) {
  fbv::RoundingScope scope;
  const DD x = DD::variable(D3::variable(Interval(-1.0, 2.0), 0), 0);
  const DD a = fbv::abs(x);
  EXPECT_TRUE(a.value().gradient()[0].contains(Interval(-1.0, 1.0)));
  EXPECT_TRUE(a.gradient()[0].value().contains(Interval(-1.0, 1.0)));
  EXPECT_EQ(a.gradient()[0].gradient()[0], Interval::entire());
  const DD y = DD::variable(D3::variable(Interval(0.5, 3.0), 1), 1);
  const DD m = fbv::max(x, y);
  EXPECT_TRUE(m.gradient()[0].value().contains(Interval(0.0, 1.0)));
  EXPECT_TRUE(m.gradient()[1].value().contains(Interval(0.0, 1.0)));
  EXPECT_EQ(m.gradient()[0].gradient()[1], Interval::entire());
  // Certain order: the branch itself, derivatives exact.
  const DD w = DD::variable(D3::variable(Interval(5.0, 6.0), 2), 2);
  EXPECT_EQ(fbv::min(y, w).gradient()[1].value(), Interval(1.0));
  EXPECT_EQ(fbv::min(y, w).gradient()[1].gradient()[1], Interval(0.0));
  EXPECT_EQ(fbv::abs(y).gradient()[1].value(), Interval(1.0));
}

// abs over a box straddling 0: the gradient must contain Clarke's [-1, 1] (and so -1 and 1,
// the derivatives on either side); min/max over overlapping boxes: the hull of both gradients.
TEST(IntervalDualOracle, KinksOfAbsMinMax) {
  fbv::RoundingScope scope;
  const D3 x = D3::variable(Interval(-1.0, 2.0), 0), y = D3::variable(Interval(1.0, 3.0), 1),
           z = D3::variable(Interval(0.0, 2.0), 2);
  const D3 a = fbv::abs(x);
  EXPECT_EQ(a.value(), Interval(0.0, 2.0));
  EXPECT_TRUE(a.gradient()[0].contains(Interval(-1.0, 1.0)));
  const D3 m = fbv::min(y, z), M = fbv::max(y, z);
  for (const D3* f : {&m, &M}) {
    EXPECT_TRUE(f->gradient()[0].contains(Interval(0.0)));
    EXPECT_TRUE(f->gradient()[1].contains(Interval(0.0, 1.0)));
    EXPECT_TRUE(f->gradient()[2].contains(Interval(0.0, 1.0)));
  }
  // Certainly ordered operands: the gradient is exactly the active one.
  const D3 w = D3::variable(Interval(5.0, 6.0), 2);
  EXPECT_EQ(fbv::min(y, w).gradient()[1], Interval(1.0));
  EXPECT_EQ(fbv::min(y, w).gradient()[2], Interval(0.0));
  EXPECT_EQ(fbv::max(y, w).gradient()[2], Interval(1.0));
  // Away from the kink, abs is exact: on [1, 3] its derivative is 1, on [-3, -1] it is -1.
  EXPECT_EQ(fbv::abs(y).gradient()[1], Interval(1.0));
  EXPECT_EQ(fbv::abs(y - 4.0).gradient()[1], Interval(-1.0));
  // A dynamic-size dual with a constant operand (empty gradient).
  using DX = fbv::Dual<Interval, Eigen::Dynamic>;
  const DX u = DX::variable(Interval(-0.5, 0.5), 0, 2);
  const DX k(Interval(0.25));
  const DX mk = fbv::max(u, k);
  EXPECT_TRUE(mk.gradient()[0].contains(Interval(0.0, 1.0)));
  EXPECT_TRUE(mk.gradient()[1].contains(Interval(0.0)));
  EXPECT_TRUE(fbv::abs(u).gradient()[0].contains(Interval(-1.0, 1.0)));
}

}  // namespace oracle
