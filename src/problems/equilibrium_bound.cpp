// k_x >= ||x_p*|| for every equilibrium x_p* reachable with the arm anywhere in its domain (29):
// x_p* solves r(x) = g_p,eff(x_p, x_a) + K_s(x_p) x_p = 0 (32).
//
// Proof by exclusion: branch and bound over D = P x A maximises ||x_p|| on {r = 0}. A box on
// which some component of r certainly differs from 0 (natural and centred forms) holds no
// equilibrium and is discarded. On the others, r's affine form, preconditioned by the inverse of
// its passive part, narrows each x_p range to where r = 0 can hold (one Gauss-Seidel pass of a
// linear interval Newton step); an empty range discards the box too. The bound is the largest
// sup ||x_p|| over the narrowed ranges of the boxes that remain.
// The witness is a proven equilibrium: Newton's method at the probe's x_a, then a Krawczyk test
// (K(X) inside X proves a unique zero in X), so the lower bound is an attained norm.
// Equilibria with x_p outside the passive domain P are outside the scope of D; boxes that
// remain on the boundary of P are reported.
#include <Eigen/LU>

#include "fbv/bnb/cover.hpp"
#include "fbv/problems/constant_problem.hpp"
#include "fbv/core/affine.hpp"
#include "fbv/core/dual.hpp"
#include "fbv/dynamics/passive_equilibrium.hpp"

namespace fbv {
namespace {

class EquilibriumNormObjective : public bnb::Objective {
 public:
  explicit EquilibriumNormObjective(const RobotModel& robot)
      : robot_(robot), point_model_(robot.rigid.cast<double>()), np_(robot.n_passive), n_(robot.nq()) {
    const auto d = robot.domain();
    passive_.assign(d.begin(), d.begin() + np_);
  }

  int dimension() const override { return n_; }

  bnb::Evaluation evaluate(const bnb::Box& box) const override {
    bnb::Evaluation e;
    using D = Dual<Interval, Eigen::Dynamic>;
    VectorX<D> xd(n_);
    for (int i = 0; i < n_; ++i) xd[i] = D::variable(box[i], i, n_);
    const VectorX<D> r = residual<D>(robot_.rigid, xd);
    const auto c = bnb::midpoint(box);
    VectorX<Interval> xc(n_);
    for (int i = 0; i < n_; ++i) xc[i] = Interval(c[i]);
    const VectorX<Interval> rc = residual<Interval>(robot_.rigid, xc);
    std::vector<double> sensitivity(n_, 0.0);
    for (int i = 0; i < np_; ++i) {
      Interval centred = rc[i];
      for (int k = 0; k < n_ && !r[i].is_constant(); ++k) {
        centred += r[i].gradient()[k] * (box[k] - Interval(c[k]));
        sensitivity[k] = std::fmax(sensitivity[k], r[i].gradient()[k].magnitude());
      }
      const auto both = intersection(r[i].value(), centred);
      if (!both || !both->contains_zero()) {
        e.infeasible = true;
        e.value = Interval::entire();
        return e;
      }
    }
    const std::optional<bnb::Box> narrowed = equilibrium_enclosure(box);
    if (!narrowed) {
      e.infeasible = true;
      e.value = Interval::entire();
      return e;
    }
    e.value = passive_norm(*narrowed);
    for (int k = 0; k < n_; ++k) e.gradient.push_back(Interval(-sensitivity[k], sensitivity[k]));
    return e;
  }

  // The box with its passive ranges narrowed to hold every equilibrium it holds; nullopt: none.
  // r(x) = C + A e + [-E, E] over the box (e in [-1, 1]^n, x_k = m_k + h_k e_k): the gravity
  // part in affine arithmetic, the spring part K_s(x_p) x_p by its centred form (the suspension's
  // expressions have no affine evaluation). For any point matrix Y, r = 0 implies Y r = 0, and
  // with Y ~ A_p^-1 row i of Y r isolates e_i: a_ii e_i in -(the rest of row i), over [-1, 1]
  // for the other symbols and the ranges already narrowed.
  std::optional<bnb::Box> equilibrium_enclosure(const bnb::Box& box) const {
    if (n_ > Affine::kMaxSymbols) return box;
    const VectorX<Affine> r = affine_residual(box);
    Eigen::MatrixXd ap(np_, np_);
    for (int i = 0; i < np_; ++i)
      for (int k = 0; k < np_; ++k) ap(i, k) = r[i].coefficient(k);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(ap);
    const Eigen::MatrixXd y = lu.isInvertible() ? Eigen::MatrixXd(lu.inverse()) : Eigen::MatrixXd::Identity(np_, np_);
    if (!y.allFinite()) return box;
    std::vector<Interval> e(n_, Interval(-1.0, 1.0));
    bnb::Box out = box;
    for (int i = 0; i < np_; ++i) {
      Affine row(0.0);
      for (int j = 0; j < np_; ++j) row += Affine(y(i, j)) * r[j];
      const double a = row.coefficient(i);
      Interval rest = Interval(row.centre()) + Interval(-row.error(), row.error());
      for (int k = 0; k < n_; ++k)
        if (k != i) rest += Interval(row.coefficient(k)) * e[k];
      if (a == 0.0) {
        if (!rest.contains_zero()) return std::nullopt;
        continue;
      }
      const auto ei = intersection(e[i], -rest / Interval(a));
      if (!ei) return std::nullopt;
      e[i] = *ei;
      const Affine xi = Affine::variable(box[i], i, n_);
      const auto narrowed = intersection(box[i], Interval(xi.centre()) + Interval(xi.coefficient(i)) * e[i]);
      if (!narrowed) return std::nullopt;
      out[i] = *narrowed;
    }
    return out;
  }

  double estimate(std::span<const double> x) const override {
    const auto xp = solve_passive(x);
    return xp ? xp->head(np_).norm() : std::numeric_limits<double>::quiet_NaN();
  }

  // A probe that is already a proven equilibrium is its own witness (so that replaying a
  // recorded witness gives the same Krawczyk box, bit for bit); any other probe is first moved
  // onto the equilibria by Newton's method.
  bnb::Witness witness(std::span<const double> probe) const override {
    const Eigen::VectorXd as_given = Eigen::Map<const Eigen::VectorXd>(probe.data(), n_);
    if (auto w = proven_equilibrium(as_given)) return *w;
    if (const auto x = solve_passive(probe))
      if (auto w = proven_equilibrium(*x)) return *w;
    return {std::vector<double>(probe.begin(), probe.end()), Interval::entire(), false};
  }

 private:
  std::optional<bnb::Witness> proven_equilibrium(const Eigen::VectorXd& x) const {
    for (int i = 0; i < np_; ++i)
      if (!passive_[i].contains(x[i])) return std::nullopt;
    for (double delta : {1e-12, 1e-10, 1e-8, 1e-6})
      if (auto box = krawczyk_box(x, delta)) return bnb::Witness{std::vector<double>(x.data(), x.data() + n_), passive_norm(*box), true};
    return std::nullopt;
  }

  // The passive rows of r over the box as affine forms in the box's n symbols.
  VectorX<Affine> affine_residual(const bnb::Box& box) const {
    VectorX<Affine> x(n_);
    for (int k = 0; k < n_; ++k) x[k] = Affine::variable(box[k], k, n_);
    const VectorX<Affine> g = effective_gravity<Affine>(robot_, robot_.rigid, x);
    using D = Dual<Interval, Eigen::Dynamic>;
    VectorX<D> xpd(np_);
    VectorX<Interval> xpc(np_);
    for (int k = 0; k < np_; ++k) xpd[k] = D::variable(box[k], k, np_), xpc[k] = Interval(box[k].midpoint());
    const VectorX<D> spring = suspension_stiffness<D>(robot_, xpd) * xpd;
    const VectorX<Interval> spring_c = suspension_stiffness<Interval>(robot_, xpc) * xpc;
    VectorX<Affine> r(np_);
    for (int i = 0; i < np_; ++i) {
      Affine s(spring_c[i]);
      for (int k = 0; k < np_ && !spring[i].is_constant(); ++k)
        s += Affine(spring[i].gradient()[k]) * (x[k] - Affine(box[k].midpoint()));
      r[i] = g[i] + s;
    }
    return r;
  }

  template <class S, class M>
  VectorX<S> residual(const ModelTpl<M>& rigid, const VectorX<S>& x) const {
    return passive_equilibrium_residual<S>(robot_, rigid, x);
  }

  Interval passive_norm(const bnb::Box& box) const {
    Interval lo(0.0), hi(0.0);
    for (int i = 0; i < np_; ++i) {
      lo += sqr(Interval(box[i].mignitude()));
      hi += sqr(Interval(box[i].magnitude()));
    }
    return Interval::raw(sqrt(lo).lower(), sqrt(hi).upper());
  }

  // Newton's method in x_p with x_a fixed, from the probe's x_p (so that every branch of
  // equilibria can be found), then from x_p = 0 (the unloaded rest position).
  std::optional<Eigen::VectorXd> solve_passive(std::span<const double> probe) const {
    if (auto x = newton(probe, true)) return x;
    return newton(probe, false);
  }

  std::optional<Eigen::VectorXd> newton(std::span<const double> probe, bool from_probe) const {
    Eigen::VectorXd start(n_);
    for (int i = 0; i < n_; ++i) start[i] = i < np_ && !from_probe ? 0.0 : probe[i];
    const auto x = newton_passive_equilibrium(robot_, point_model_, start);
    if (!x) return std::nullopt;
    for (int i = 0; i < np_; ++i)
      if (!passive_[i].contains((*x)[i])) return std::nullopt;
    return x;
  }

  // The Krawczyk box of x, when it lies inside the passive domain.
  std::optional<bnb::Box> krawczyk_box(const Eigen::VectorXd& x, double delta) const {
    RoundingScope rounding;
    const auto proven = krawczyk_passive_equilibrium(robot_, x, delta);
    if (!proven) return std::nullopt;
    for (int i = 0; i < np_; ++i)
      if (!passive_[i].contains((*proven)[i])) return std::nullopt;
    return bnb::Box(proven->data(), proven->data() + n_);
  }

  const RobotModel& robot_;
  ModelTpl<double> point_model_;
  int np_, n_;
  bnb::Box passive_;
};

}  // namespace

ConstantProblem detail::equilibrium_problem(const RobotModel& robot) {
  ConstantProblem p = problem_over(robot, ConstantId::kKx);
  p.objective = std::make_unique<EquilibriumNormObjective>(robot);
  p.note = "max ||x_p|| over equilibria in D (exclusion of boxes where g_p,eff + K_s x_p != 0); "
           "lower: a Krawczyk-proven equilibrium";
  return p;
}

bool equilibria_may_reach_passive_boundary(const RobotModel& robot, const bnb::Cover& cover) {
  const bnb::Box p = detail::passive_domain(robot);
  const auto touches = [&](const bnb::Box& b) {
    for (int i = 0; i < robot.n_passive; ++i)
      if (b[i].lower() <= p[i].lower() || b[i].upper() >= p[i].upper()) return true;
    return false;
  };
  const EquilibriumNormObjective objective(robot);
  RoundingScope rounding;
  bool reaches = false;
  bnb::for_each_leaf(cover, [&](const bnb::Box& leaf, double bound) {
    if (reaches || bound == -std::numeric_limits<double>::infinity()) return;  // excluded: holds no equilibrium
    // A leaf on the boundary whose equilibria the narrowing keeps inside P does not reach it.
    if (!touches(leaf)) return;
    const auto narrowed = objective.equilibrium_enclosure(leaf);
    reaches = narrowed && touches(*narrowed);
  });
  return reaches;
}

}  // namespace fbv
