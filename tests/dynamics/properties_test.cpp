// Identities the dynamics must satisfy at random states of random trees (double and Dual<double>).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>

#include "boxes.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/derivatives.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/mass_matrix_derivatives.hpp"
#include "fbv/dynamics/potential_energy.hpp"
#include "fbv/dynamics/rnea.hpp"
#include "random_model.hpp"

namespace fbv::test {
namespace {

constexpr int kNq = 7;
constexpr int kModels = 20;
constexpr int kStatesPerModel = 20;
constexpr double kExact = 1e-11;      // identities up to rounding
constexpr double kFiniteDiff = 1e-7;  // against central differences, step kStep
constexpr double kStep = 1e-5;

// Runs check(model, q, qd) at kStatesPerModel random states of each of kModels random trees.
void for_random_states(std::uint64_t seed,
                       const std::function<void(const ModelTpl<double>&, const Eigen::VectorXd&,
                                                const Eigen::VectorXd&)>& check) {
  RandomModelGenerator gen(seed);
  for (int m = 0; m < kModels; ++m) {
    const ModelTpl<double> model = gen.model({.nq = kNq}).cast<double>();
    for (int s = 0; s < kStatesPerModel; ++s)
      check(model, gen.vector(kNq, M_PI), gen.vector(kNq, 2.0));
  }
}

// Central differences of f (a vector or matrix of q) along each coordinate.
std::vector<Eigen::MatrixXd> finite_differences(
    const std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& q) {
  std::vector<Eigen::MatrixXd> d;
  for (int k = 0; k < q.size(); ++k) {
    Eigen::VectorXd plus = q, minus = q;
    plus[k] += kStep;
    minus[k] -= kStep;
    d.push_back((f(plus) - f(minus)) / (2 * kStep));
  }
  return d;
}

TEST(DynamicsProperties, MassMatrixIsSymmetricPositiveDefinite) {
  for_random_states(
      201, [](const ModelTpl<double>& model, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
        DataTpl<double> data(model);
        const Eigen::MatrixXd h = mass_matrix(model, data, q);
        EXPECT_EQ(h, h.transpose());
        EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(h).info(), Eigen::Success);
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues().minCoeff(), 0.0);
      });
}

// tau = H qdd + C qd + g, and the RNEA's gravity equals the composite-moment gravity.
TEST(DynamicsProperties, RneaSplitsIntoMassCoriolisAndGravity) {
  RandomModelGenerator accelerations(202);
  for_random_states(202, [&](const ModelTpl<double>& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd) {
    DataTpl<double> data(model);
    const Eigen::VectorXd qdd = accelerations.vector(kNq, 5.0), zero = Eigen::VectorXd::Zero(kNq);
    const Eigen::VectorXd tau = rnea(model, data, q, qd, qdd);
    const Eigen::VectorXd sum = mass_matrix(model, data, q) * qdd +
                                coriolis_times_velocity(model, data, q, qd) +
                                gravity_vector(model, data, q);
    EXPECT_LT(relative_error(sum, tau), kExact);
    const Eigen::VectorXd g = gravity_vector(model, data, q);
    EXPECT_LT(relative_error(rnea(model, data, q, zero, zero), g), kExact);
  });
}

TEST(DynamicsProperties, GravityIsTheGradientOfPotentialEnergy) {
  for_random_states(
      203, [](const ModelTpl<double>& model, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
        DataTpl<double> data(model);
        const auto energy = [&](const Eigen::VectorXd& x) {
          return Eigen::MatrixXd::Constant(1, 1, potential_energy(model, data, x));
        };
        const std::vector<Eigen::MatrixXd> gradient = finite_differences(energy, q);
        Eigen::VectorXd fd(kNq);
        for (int k = 0; k < kNq; ++k) fd[k] = gradient[k](0, 0);
        EXPECT_LT(relative_error(gravity_vector(model, data, q), fd), kFiniteDiff);
        // And exactly, by forward-mode differentiation.
        DataTpl<Dual<double, kNq>> dual_data(model);
        const Dual<double, kNq> p = potential_energy(model, dual_data, seed_variables<kNq>(q));
        EXPECT_LT(relative_error(gravity_vector(model, data, q), p.gradient()), kExact);
      });
}

TEST(DynamicsProperties, GravityJacobianIsSymmetricAndMatchesFiniteDifferences) {
  for_random_states(204, [](const ModelTpl<double>& model, const Eigen::VectorXd& q,
                            const Eigen::VectorXd&) {
    DataTpl<double> data(model);
    const Eigen::MatrixXd jacobian = gravity_jacobian(model, q);
    EXPECT_LT(relative_error(jacobian, Eigen::MatrixXd(jacobian.transpose())), kExact);
    // The closed form against forward differentiation of gravity_vector.
    DataTpl<Dual<double, kNq>> dual_data(model);
    const VectorX<Dual<double, kNq>>& g = gravity_vector(model, dual_data, seed_variables<kNq>(q));
    Eigen::MatrixXd by_duals(kNq, kNq);
    for (int i = 0; i < kNq; ++i)
      for (int k = 0; k < kNq; ++k) by_duals(i, k) = partial_derivative(g[i], k);
    EXPECT_LT(relative_error(by_duals, jacobian), kExact);
    const std::vector<Eigen::MatrixXd> fd = finite_differences(
        [&](const Eigen::VectorXd& x) { return Eigen::MatrixXd(gravity_vector(model, data, x)); },
        q);
    Eigen::MatrixXd fd_jacobian(kNq, kNq);
    for (int k = 0; k < kNq; ++k) fd_jacobian.col(k) = fd[k];
    EXPECT_LT(relative_error(jacobian, fd_jacobian), kFiniteDiff);
    // The Hessian of the potential energy by nested duals is the same matrix.
    using Second = Dual<Dual<double, kNq>, kNq>;
    DataTpl<Second> second_data(model);
    VectorX<Second> x(kNq);
    for (int k = 0; k < kNq; ++k)
      x[k] = Second(Dual<double, kNq>::variable(q[k], k),
                    Eigen::Matrix<Dual<double, kNq>, kNq, 1>::Unit(k));
    const Second p = potential_energy(model, second_data, x);
    Eigen::MatrixXd hessian(kNq, kNq);
    for (int i = 0; i < kNq; ++i)
      for (int k = 0; k < kNq; ++k) hessian(i, k) = p.gradient()[i].gradient()[k];
    EXPECT_LT(relative_error(hessian, jacobian), kExact);
  });
}

TEST(DynamicsProperties, MassMatrixDerivativesMatchFiniteDifferences) {
  for_random_states(205, [](const ModelTpl<double>& model, const Eigen::VectorXd& q,
                            const Eigen::VectorXd&) {
    DataTpl<double> data(model);
    const std::vector<Eigen::MatrixXd> dH = mass_matrix_derivatives(model, q);
    const std::vector<Eigen::MatrixXd> fixed = mass_matrix_derivatives<kNq>(model, q);
    const std::vector<Eigen::MatrixXd> fd = finite_differences(
        [&](const Eigen::VectorXd& x) { return Eigen::MatrixXd(mass_matrix(model, data, x)); }, q);
    for (int k = 0; k < kNq; ++k) {
      EXPECT_EQ(dH[k], dH[k].transpose());
      EXPECT_LT(relative_error(fixed[k], dH[k]), kExact);
      EXPECT_LT((dH[k] - fd[k]).cwiseAbs().maxCoeff(),
                kFiniteDiff * std::max(1.0, fd[k].cwiseAbs().maxCoeff()));
    }
  });
}

// With C_ij = Σ_k Γ_ijk qd_k from the Christoffel symbols: C qd is the RNEA's, Ḣ − 2C is
// skew-symmetric.
TEST(DynamicsProperties, ChristoffelCoriolisMatchesRneaAndMakesHdotMinus2CSkew) {
  for_random_states(
      206, [](const ModelTpl<double>& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
        DataTpl<double> data(model);
        const std::vector<Eigen::MatrixXd> dH = mass_matrix_derivatives<kNq>(model, q);
        const std::vector<Eigen::MatrixXd> gamma = christoffel_symbols(dH);
        Eigen::MatrixXd c(kNq, kNq), h_dot = Eigen::MatrixXd::Zero(kNq, kNq);
        for (int i = 0; i < kNq; ++i) c.row(i) = (gamma[i] * qd).transpose();
        for (int k = 0; k < kNq; ++k) h_dot += dH[k] * qd[k];
        const Eigen::VectorXd cqd = coriolis_times_velocity(model, data, q, qd);
        EXPECT_LT(relative_error(Eigen::VectorXd(c * qd), cqd), kExact);
        Eigen::VectorXd quadratic(kNq);
        for (int i = 0; i < kNq; ++i) quadratic[i] = qd.dot(gamma[i] * qd);
        EXPECT_LT(relative_error(quadratic, cqd), kExact);
        const Eigen::MatrixXd n = h_dot - 2 * c;
        EXPECT_LT((n + n.transpose()).cwiseAbs().maxCoeff(),
                  kExact * std::max(1.0, n.cwiseAbs().maxCoeff()));
      });
}

}  // namespace
}  // namespace fbv::test
