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

}  // namespace fbv
