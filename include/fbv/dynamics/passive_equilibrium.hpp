// The base's equilibrium for a fixed arm configuration: x_p* solves
// r(x) = g_p,eff(x_p, x_a) + K_s(x_p) x_p = 0 (32), the passive rows of (1) at rest with the
// suspension force -K_s(x_p) x_p measured from the preloaded rest position.
#pragma once

#include <Eigen/LU>
#include <optional>

#include "fbv/core/dual.hpp"
#include "fbv/dynamics/robot_quantities.hpp"

namespace fbv {

template <class S, class M>
VectorX<S> passive_equilibrium_residual(const RobotModel& robot, const ModelTpl<M>& rigid, const VectorX<S>& x) {
  const int np = robot.n_passive;
  const VectorX<S> g = effective_gravity<S>(robot, rigid, x);
  const VectorX<S> xp = x.head(np);
  const MatrixX<S> k = suspension_stiffness<S>(robot, xp);
  return g.head(np) + k * xp;
}

// Newton's method in x_p with x_a fixed, from x's passive part (30 iterations at most, or until
// the step is below 1e-15 relative). Returns the last iterate, unchecked: callers verify it
// (residual, domain, Krawczyk); nullopt if a step is not finite.
inline std::optional<Eigen::VectorXd> newton_passive_equilibrium(const RobotModel& robot,
                                                                 const ModelTpl<double>& point_model,
                                                                 Eigen::VectorXd x) {
  using D = Dual<double, Eigen::Dynamic>;
  const int np = robot.n_passive, n = robot.nq();
  for (int it = 0; it < 30; ++it) {
    VectorX<D> xd(n);
    for (int i = 0; i < n; ++i) xd[i] = i < np ? D::variable(x[i], i, np) : D(x[i]);
    const VectorX<D> r = passive_equilibrium_residual<D>(robot, point_model, xd);
    Eigen::VectorXd rv(np);
    Eigen::MatrixXd j(np, np);
    for (int i = 0; i < np; ++i) {
      rv[i] = r[i].value();
      for (int k = 0; k < np; ++k) j(i, k) = r[i].is_constant() ? 0.0 : r[i].gradient()[k];
    }
    const Eigen::VectorXd step = j.fullPivLu().solve(rv);
    if (!step.allFinite()) return std::nullopt;
    x.head(np) -= step;
    if (step.norm() <= 1e-15 * (1.0 + x.head(np).norm())) break;
  }
  return x;
}

// Krawczyk's test around x (x_a exact): with X = x_p +- delta (1 + |x_p|) per coordinate and Y the
// inverse of J's midpoint, K(X) = x_p - Y r(x) + (I - Y J(X)) (X - x_p) inside the interior of X
// proves that r(., x_a) has exactly one zero in X. Returns X with x_a appended as point ranges;
// nullopt when the test fails. Needs a RoundingScope.
inline std::optional<IntervalVectorX> krawczyk_passive_equilibrium(const RobotModel& robot, const Eigen::VectorXd& x,
                                                                   double delta) {
  const int np = robot.n_passive, n = robot.nq();
  IntervalVectorX box(n);
  for (int i = 0; i < n; ++i) {
    const double r = i < np ? delta * (1.0 + std::fabs(x[i])) : 0.0;
    box[i] = Interval(x[i] - r, x[i] + r);
  }
  using D = Dual<Interval, Eigen::Dynamic>;
  VectorX<D> xd(n);
  for (int i = 0; i < n; ++i) xd[i] = i < np ? D::variable(box[i], i, np) : D(box[i]);
  const VectorX<D> rx = passive_equilibrium_residual<D>(robot, robot.rigid, xd);
  VectorX<Interval> xc(n);
  for (int i = 0; i < n; ++i) xc[i] = Interval(x[i]);
  const VectorX<Interval> rc = passive_equilibrium_residual<Interval>(robot, robot.rigid, xc);
  Eigen::MatrixXd jm(np, np);
  for (int i = 0; i < np; ++i)
    for (int k = 0; k < np; ++k) jm(i, k) = rx[i].is_constant() ? 0.0 : rx[i].gradient()[k].midpoint();
  const Eigen::MatrixXd y = jm.inverse();
  if (!y.allFinite()) return std::nullopt;
  for (int i = 0; i < np; ++i) {
    Interval k = Interval(x[i]);
    for (int j = 0; j < np; ++j) {
      k -= Interval(y(i, j)) * rc[j];
      Interval m = Interval(i == j ? 1.0 : 0.0);
      for (int l = 0; l < np; ++l) m -= Interval(y(i, l)) * (rx[l].is_constant() ? Interval(0.0) : rx[l].gradient()[j]);
      k += m * (box[j] - Interval(x[j]));
    }
    if (!(box[i].lower() < k.lower() && k.upper() < box[i].upper())) return std::nullopt;
  }
  return box;
}

}  // namespace fbv
