// k_C >= max over D and v != 0 of ||C(x, v) v|| / ||v||^2 (30). C(x, v) v = Gamma(x)[v, v] with
// the Christoffel symbols Gamma_i = (gamma[i](j, k)) of dH/dx, so v is never sampled: on a box,
//   ||Gamma[v, v]||^2 = sum_i (v^T Gamma_i v)^2 <= sum_i rho(Gamma_i)^2 ||v||^4,
// where rho(Gamma_i) is the proven spectral-norm bound of the symmetric interval matrix Gamma_i
// over the box. The lower bound is ||Gamma(x)[v, v]|| at a point x and a unit v found by a
// fixed-point (tensor power) iteration, evaluated in interval arithmetic.
#include "fbv/problems/constant_problem.hpp"
#include "fbv/dynamics/mass_matrix_derivatives.hpp"
#include "fbv/linalg/symmetric_eigen_bounds.hpp"

#include <Eigen/Eigenvalues>

namespace fbv {
namespace {

// A unit v (approximately) maximising ||Gamma[v, v]|| for point symmetric matrices Gamma_i.
Eigen::VectorXd best_direction(const std::vector<Eigen::MatrixXd>& gamma) {
  const int n = static_cast<int>(gamma.size());
  auto value = [&](const Eigen::VectorXd& v) {
    double s = 0;
    for (const auto& g : gamma) s += std::pow(v.dot(g * v), 2);
    return s;
  };
  Eigen::VectorXd best = Eigen::VectorXd::Unit(n, 0);
  double best_value = -1;
  for (const auto& g : gamma) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (g + g.transpose()));
    for (int start : {0, n - 1}) {
      Eigen::VectorXd v = es.eigenvectors().col(start);
      for (int it = 0; it < 60; ++it) {
        Eigen::VectorXd next = Eigen::VectorXd::Zero(n);
        for (const auto& gi : gamma) next += v.dot(gi * v) * (gi * v);
        if (next.norm() == 0) break;
        v = next.normalized();
      }
      if (const double f = value(v); f > best_value) best_value = f, best = v;
    }
  }
  return best;
}

class CoriolisObjective : public bnb::Objective {
 public:
  explicit CoriolisObjective(const RobotModel& robot) : robot_(robot), point_model_(robot.rigid.cast<double>()) {}

  int dimension() const override { return robot_.nq(); }

  bnb::Evaluation evaluate(const bnb::Box& box) const override {
    const int n = robot_.nq();
    VectorX<Interval> x(n);
    for (int i = 0; i < n; ++i) x[i] = box[i];
    const std::vector<MatrixX<Interval>> dH = mass_matrix_derivatives(robot_.rigid, x);
    const std::vector<MatrixX<Interval>> gamma = christoffel_symbols(dH);
    Interval bound_sq(0.0);
    for (const auto& g : gamma) {
      const EigenvalueBounds b = symmetric_eigenvalue_bounds(g);
      bound_sq += sqr(Interval(std::fmax(std::fabs(b.max_upper), std::fabs(b.min_lower))));
    }
    // Lower side: ||[Gamma][v, v]|| for the direction that is best at the box centre.
    std::vector<Eigen::MatrixXd> centre(n, Eigen::MatrixXd(n, n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) centre[i](j, k) = gamma[i](j, k).midpoint();
    const Eigen::VectorXd v = best_direction(centre);
    Interval vv(0.0), attained_sq(0.0);
    for (int j = 0; j < n; ++j) vv += sqr(Interval(v[j]));
    for (int i = 0; i < n; ++i) {
      Interval q(0.0);
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) q += gamma[i](j, k) * Interval(v[j]) * Interval(v[k]);
      attained_sq += sqr(Interval(q.mignitude()));
    }
    bnb::Evaluation e;
    const double lower = (sqrt(attained_sq) / vv).lower();
    const double upper = sqrt(bound_sq).upper();
    e.value = Interval::raw(std::fmin(lower, upper), upper);
    // Smear proxy: how much H varies along each coordinate (Gamma is built from dH/dx_k).
    for (int k = 0; k < n; ++k) {
      double m = 0;
      for (Eigen::Index a = 0; a < dH[k].size(); ++a) m = std::fmax(m, dH[k](a).magnitude());
      e.gradient.push_back(Interval(-m, m));
    }
    return e;
  }

  double estimate(std::span<const double> x) const override {
    const int n = robot_.nq();
    VectorX<double> q(n);
    for (int i = 0; i < n; ++i) q[i] = x[i];
    const std::vector<MatrixX<double>> gamma = christoffel_symbols(mass_matrix_derivatives(point_model_, q));
    const std::vector<Eigen::MatrixXd> g(gamma.begin(), gamma.end());
    const Eigen::VectorXd v = best_direction(g);
    double s = 0;
    for (const auto& gi : g) s += std::pow(v.dot(gi * v), 2);
    return std::sqrt(s);
  }

 private:
  const RobotModel& robot_;
  ModelTpl<double> point_model_;
};

}  // namespace

ConstantProblem detail::coriolis_problem(const RobotModel& robot) {
  ConstantProblem p = problem_over(robot, ConstantId::kKC);
  p.objective = std::make_unique<CoriolisObjective>(robot);
  p.note = "upper: sqrt(sum_i rho(Gamma_i)^2) per box; lower: ||Gamma(x)[v,v]|| at the witness";
  return p;
}

}  // namespace fbv
