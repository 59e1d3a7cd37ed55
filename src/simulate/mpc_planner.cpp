#include "fbv/simulate/mpc_planner.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/rnea.hpp"
#include "fbv/simulate/closed_loop.hpp"
#include "fbv/simulate/experiment.hpp"

namespace fbv {
namespace {

// s^m (1 - s)^2 and its first two derivatives in s (m >= 2).
struct Bump {
  double value, slope, curvature;
};
Bump bump(int m, double s) {
  const auto p = [s](int e) { return std::pow(s, e); };
  return {p(m) - 2 * p(m + 1) + p(m + 2), m * p(m - 1) - 2 * (m + 1) * p(m) + (m + 2) * p(m + 1),
          m * (m - 1) * p(m - 2) - 2 * (m + 1) * m * p(m - 1) + (m + 2) * (m + 1) * p(m)};
}

// The simplified model of (63) over one plan: the passive state (x_p, xd_p) under the arm
// moving exactly along the plan.
class SimplifiedModel {
 public:
  SimplifiedModel(const RobotModel& robot, const Eigen::VectorXd& x_ref, const MpcOptions& options)
      : robot_(robot), rigid_(robot.rigid.cast<double>()), data_(rigid_), x_ref_(x_ref), options_(options) {}

  // sqrt-weighted samples of (63)'s integrand at the RK4 points, trapezoidal weights, so that
  // their sum of squares is the quadrature of J.
  void residuals(const PlannedReference& plan, const Eigen::VectorXd& xp0, const Eigen::VectorXd& xdp0,
                 double* out) {
    const int np = robot_.n_passive, n = robot_.nq(), steps = step_count();
    const double h = plan.duration / steps, sqrt_w = std::sqrt(options_.state_weight),
                 sqrt_r = std::sqrt(options_.acceleration_weight);
    Eigen::VectorXd z(2 * np);
    z << xp0, xdp0;
    for (int k = 0;; ++k) {
      const double t = plan.t0 + k * h;
      const PlannedReference::Point a = plan.at(t);
      const double weight = std::sqrt(h * (k == 0 || k == steps ? 0.5 : 1.0));
      Eigen::Map<Eigen::VectorXd> state(out + k * (n + robot_.n_active), n);
      state.head(np) = z.head(np) - x_ref_.head(np);
      state.tail(robot_.n_active) = a.position - x_ref_.tail(robot_.n_active);
      state *= weight * sqrt_w;
      Eigen::Map<Eigen::VectorXd>(out + k * (n + robot_.n_active) + n, robot_.n_active) = weight * sqrt_r * a.acceleration;
      if (k == steps) break;
      const Eigen::VectorXd k1 = rate(plan, t, z), k2 = rate(plan, t + h / 2, z + h / 2 * k1),
                            k3 = rate(plan, t + h / 2, z + h / 2 * k2), k4 = rate(plan, t + h, z + h * k3);
      z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }

  int residual_count() const { return (step_count() + 1) * (robot_.nq() + robot_.n_active); }

 private:
  int step_count() const { return std::max(1, static_cast<int>(std::lround(options_.horizon / options_.model_step))); }

  // d/dt (x_p, xd_p): H_pp xdd_p = tau_p - [H xdd + C xd + g]_p at xdd_p = 0, the arm on the plan.
  Eigen::VectorXd rate(const PlannedReference& plan, double t, const Eigen::VectorXd& z) {
    const int np = robot_.n_passive, n = robot_.nq();
    const PlannedReference::Point a = plan.at(t);
    Eigen::VectorXd q(n), qd(n), qdd(n);
    q << z.head(np), a.position;
    qd << z.tail(np), a.velocity;
    qdd << Eigen::VectorXd::Zero(np), a.acceleration;
    const Eigen::VectorXd coupling = rnea(rigid_, data_, q, qd, qdd).head(np);
    const Eigen::MatrixXd H_pp = mass_matrix(rigid_, data_, q).topLeftCorner(np, np);
    Eigen::VectorXd dz(2 * np);
    dz << z.tail(np), H_pp.llt().solve(suspension_force(robot_, z.head(np), z.tail(np)) - coupling);
    return dz;
  }

  const RobotModel& robot_;
  ModelTpl<double> rigid_;
  DataTpl<double> data_;
  Eigen::VectorXd x_ref_;
  MpcOptions options_;
};

PlannedReference unshaped_plan(const RobotModel& robot, const Eigen::VectorXd& x_ref, double t0, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& xd, const MpcOptions& options) {
  const int na = robot.n_active;
  return {t0, options.horizon, x.tail(na), xd.tail(na), x_ref.tail(na), Eigen::MatrixXd::Zero(na, options.shape_terms)};
}

// Ceres' view of a plan: the shape coefficients (column-major, n_a x shape_terms) -> residuals.
struct PlanResiduals {
  SimplifiedModel* model;
  PlannedReference* plan;
  const Eigen::VectorXd* xp0;
  const Eigen::VectorXd* xdp0;
  bool operator()(double const* const* parameters, double* residuals) const {
    plan->shape = Eigen::Map<const Eigen::MatrixXd>(parameters[0], plan->shape.rows(), plan->shape.cols());
    model->residuals(*plan, *xp0, *xdp0, residuals);
    // A shape whose simplified model blows up within the horizon is a failed step for the
    // trust region, not an error (returning false keeps Ceres from logging it as one).
    return Eigen::Map<const Eigen::VectorXd>(residuals, model->residual_count()).allFinite();
  }
};

}  // namespace

PlannedReference::Point PlannedReference::at(double t) const {
  const Eigen::Index na = target.size();
  const double s = (t - t0) / duration;
  if (s >= 1) return {target, Eigen::VectorXd::Zero(na), Eigen::VectorXd::Zero(na)};
  const double T = duration;
  // Cubic Hermite basis: h00 start, h10 start slope (times T), h01 end.
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s;
  const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -6 * s * s + 6 * s;
  const double c00 = 12 * s - 6, c10 = 6 * s - 4, c01 = -12 * s + 6;
  Point p{h00 * start + h10 * T * start_velocity + h01 * target, (d00 * start + d10 * T * start_velocity + d01 * target) / T,
          (c00 * start + c10 * T * start_velocity + c01 * target) / (T * T)};
  for (Eigen::Index k = 0; k < shape.cols(); ++k) {
    const Bump b = bump(static_cast<int>(k) + 2, s);
    p.position += b.value * shape.col(k);
    p.velocity += b.slope / T * shape.col(k);
    p.acceleration += b.curvature / (T * T) * shape.col(k);
  }
  return p;
}

Eigen::VectorXd mpc_reference_state(const RobotModel& robot, const Eigen::VectorXd& target) {
  Eigen::VectorXd x_ref(robot.nq());
  x_ref << base_equilibrium(robot, target), target;
  return x_ref;
}

PlannedReference plan_reference(const RobotModel& robot, const Eigen::VectorXd& x_ref, double t0, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& xd, const MpcOptions& options) {
  const int np = robot.n_passive;
  PlannedReference plan = unshaped_plan(robot, x_ref, t0, x, xd, options);
  SimplifiedModel model(robot, x_ref, options);
  const Eigen::VectorXd xp0 = x.head(np), xdp0 = xd.head(np);
  std::vector<double> shape(plan.shape.size(), 0.0);
  std::vector<double> residuals(model.residual_count());
  PlanResiduals evaluate{&model, &plan, &xp0, &xdp0};
  const double* start = shape.data();
  // Ceres cannot start from a point it cannot evaluate: the cubic is then the plan.
  if (!evaluate(&start, residuals.data())) return plan;
  // Numeric differences: the suspension's K_s(x_p), B_s(x_p) are evaluated in double only.
  auto* cost = new ceres::DynamicNumericDiffCostFunction<PlanResiduals>(
      new PlanResiduals(evaluate));
  cost->AddParameterBlock(static_cast<int>(shape.size()));
  cost->SetNumResiduals(model.residual_count());
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, shape.data());
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = 1;  // run_scenarios already runs the moves in parallel
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  plan.shape = Eigen::Map<const Eigen::MatrixXd>(shape.data(), plan.shape.rows(), plan.shape.cols());
  return plan;
}

double planned_cost(const RobotModel& robot, const Eigen::VectorXd& x_ref, const Eigen::VectorXd& x,
                    const Eigen::VectorXd& xd, const PlannedReference& plan, const MpcOptions& options) {
  SimplifiedModel model(robot, x_ref, options);
  std::vector<double> r(model.residual_count());
  model.residuals(plan, x.head(robot.n_passive), xd.head(robot.n_passive), r.data());
  return Eigen::Map<const Eigen::VectorXd>(r.data(), r.size()).squaredNorm();
}

bool arrived(const Eigen::VectorXd& target, const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a,
             const MpcOptions& options) {
  return (x_a - target).cwiseAbs().maxCoeff() <= options.arrival_tolerance &&
         xd_a.cwiseAbs().maxCoeff() <= options.arrival_tolerance;
}

}  // namespace fbv
