// The paper's model-predictive trajectory planner (Section VI, (63)): the desired joint
// trajectory x_a,d(t) that the PID tracks, re-planned every replan_period from the measured
// base (the arm as MpcOptions::arm_start says). A plan minimises, by Ceres' Levenberg-Marquardt,
//   J = int_0^t_end ((x - x_ref)' W (x - x_ref) + xdd_a,d' R xdd_a,d) dt,   W = w I, R = r I,
// on positions only (W is n x n in the paper), x_ref = (x_p* at the target, the target), over a
// simplified model: the active joints follow x_a,d exactly and the base answers through the
// passive rows of H xdd + C xd + g = tau with the suspension force (7). A plan is a quintic-like
// curve that starts at the arm's (x_a, xd_a) and ends at the target at rest at t0 + t_end; the
// optimiser chooses its shape (docs/simulation.md, "The planner").
#pragma once

#include <Eigen/Core>

#include "fbv/model/robot_model.hpp"

namespace fbv {

// Where a re-plan starts the arm. The base always starts at its measured state: the plan
// cannot move it and has to predict it. kReference: where the last plan has the arm (the first
// plan: its measured state), the simplified model's perfect-tracking assumption, which keeps
// x_a,d continuous; kMeasured: the measured arm, which resets x~_a to 0 at every re-plan and
// so feeds the arm's state back through the planner, around the PID the certificate is about.
enum class PlanStart { kReference, kMeasured };

struct MpcOptions {
  double state_weight = 0.01;       // w, W = w I on the positions of all n coordinates
  double acceleration_weight = 3;   // r, R = r I on the active accelerations
  double horizon = 0.2;             // t_end, s
  double replan_period = 0.05;      // s, rounded to whole closed-loop steps; <= horizon
  int shape_terms = 2;              // free coefficients per active joint (2: the general quintic)
  double model_step = 0.01;         // RK4 step of the simplified model, s
  // Re-planning stops, and the PID holds the target, once every active joint is within this
  // distance of it (rad, m) and slower than this (per s): the plans would be the target itself.
  double arrival_tolerance = 1e-3;
  int max_iterations = 50;  // Levenberg-Marquardt iterations per plan
  PlanStart arm_start = PlanStart::kReference;
};

// x_a,d on [t0, t0 + duration]: the cubic Hermite curve from (start, start_velocity) to
// (target, 0) plus s^2 (1 - s)^2 sum_k shape(:, k) s^k, s = (t - t0) / duration, which keeps the
// four end conditions for every shape; the target at rest after t0 + duration.
struct PlannedReference {
  double t0 = 0, duration = 0;
  Eigen::VectorXd start, start_velocity, target;  // n_a
  Eigen::MatrixXd shape;                          // n_a x shape_terms

  struct Point {
    Eigen::VectorXd position, velocity, acceleration;
  };
  Point at(double t) const;
};

// x_ref of (63): the base equilibrium at the target (base_equilibrium: InputError if none), the target.
Eigen::VectorXd mpc_reference_state(const RobotModel& robot, const Eigen::VectorXd& target);

// The plan from the state (x, xd) at t0 towards x_ref (the base's part is predicted from x, xd;
// the arm's is where the plan starts); deterministic.
PlannedReference plan_reference(const RobotModel& robot, const Eigen::VectorXd& x_ref, double t0,
                                const Eigen::VectorXd& x, const Eigen::VectorXd& xd, const MpcOptions& options);

// J (63) of `plan` on the simplified model from (x, xd), by the planner's own quadrature
// (trapezoidal over the RK4 points): what plan_reference minimises.
double planned_cost(const RobotModel& robot, const Eigen::VectorXd& x_ref, const Eigen::VectorXd& x,
                    const Eigen::VectorXd& xd, const PlannedReference& plan, const MpcOptions& options);

// Whether re-planning may stop: every active joint within arrival_tolerance of the target and
// slower than arrival_tolerance per second.
bool arrived(const Eigen::VectorXd& target, const Eigen::VectorXd& x_a, const Eigen::VectorXd& xd_a,
             const MpcOptions& options);

}  // namespace fbv
