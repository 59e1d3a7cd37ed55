#include "fbv/linalg/symmetric_eigen_bounds.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

namespace fbv {
namespace {

// Random symmetric interval matrix around a random centre with random radii.
IntervalMatrixX random_interval_matrix(std::mt19937_64& rng, int n, double radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.0, radius);
  IntervalMatrixX a(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      const double c = u(rng) * (i == j ? 3.0 : 1.0), w = r(rng);
      a(i, j) = a(j, i) = Interval(c - w, c + w);
    }
  return a;
}

Eigen::MatrixXd random_member(std::mt19937_64& rng, const IntervalMatrixX& a) {
  std::uniform_real_distribution<double> t(0.0, 1.0);
  Eigen::MatrixXd s(a.rows(), a.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j <= i; ++j) {
      // Endpoints often: extreme eigenvalues of interval matrices sit at vertex matrices.
      const double x = t(rng);
      const double v = x < 0.3 ? a(i, j).lower() : x > 0.7 ? a(i, j).upper() : a(i, j).lower() + t(rng) * (a(i, j).upper() - a(i, j).lower());
      s(i, j) = s(j, i) = v;
    }
  return s;
}

TEST(SymmetricEigenBounds, EncloseEveryMemberOnRandomMatrices) {
  std::mt19937_64 rng(7);
  int violations = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    RoundingScope rounding;
    const int n = 1 + trial % 7;
    const IntervalMatrixX a = random_interval_matrix(rng, n, trial % 3 == 0 ? 0.0 : 0.05);
    const EigenvalueBounds b = symmetric_eigenvalue_bounds(a);
    for (int k = 0; k < 50; ++k) {
      const Eigen::MatrixXd s = random_member(rng, a);
      const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s).eigenvalues();
      const double tol = 1e-13 * (1.0 + s.cwiseAbs().maxCoeff());
      if (ev[n - 1] > b.max_upper + tol || ev[0] < b.min_lower - tol) ++violations;
      if (ev[n - 1] < b.max_lower - tol || ev[0] > b.min_upper + tol) ++violations;
    }
  }
  EXPECT_EQ(violations, 0);
}

TEST(SymmetricEigenBounds, TightOnPointMatrices) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    RoundingScope rounding;
    const int n = 2 + trial % 6;
    const IntervalMatrixX a = random_interval_matrix(rng, n, 0.0);
    const EigenvalueBounds b = symmetric_eigenvalue_bounds(a, 30);
    EXPECT_LT(b.max_upper - b.max_lower, 1e-9) << "n=" << n;
    EXPECT_LT(b.min_upper - b.min_lower, 1e-9) << "n=" << n;
  }
}

TEST(SymmetricEigenBounds, IntervalCholeskyRejectsIndefiniteMembers) {
  RoundingScope rounding;
  IntervalMatrixX a(2, 2);
  a << Interval(1.0), Interval(0.5, 1.5), Interval(0.5, 1.5), Interval(1.0);  // member [[1,1.5],[1.5,1]] is indefinite
  EXPECT_FALSE(certainly_positive_definite(a));
  a(0, 1) = a(1, 0) = Interval(0.5, 0.9);
  EXPECT_TRUE(certainly_positive_definite(a));
}

TEST(SymmetricEigenBounds, SymmetricPartOfNonSymmetricMatrix) {
  RoundingScope rounding;
  IntervalMatrixX m(2, 2);
  m << Interval(2.0), Interval(4.0), Interval(0.0), Interval(2.0);
  const IntervalMatrixX s = symmetric_part(m);
  EXPECT_TRUE(s(0, 1).contains(2.0));
  const EigenvalueBounds b = symmetric_eigenvalue_bounds(s, 30);
  EXPECT_NEAR(b.max_upper, 4.0, 1e-9);
  EXPECT_NEAR(b.min_lower, 0.0, 1e-9);
}

}  // namespace
}  // namespace fbv
