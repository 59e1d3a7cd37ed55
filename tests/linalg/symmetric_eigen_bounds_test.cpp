#include "fbv/linalg/symmetric_eigen_bounds.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cfloat>
#include <limits>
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

// Issue 19 #5: the symmetric part of a gain of 1e308 overflowed to [DBL_MAX, inf], and the
// bisection between an attained value and the infinite Gershgorin bound computed inf - inf.
TEST(SymmetricEigenBounds, OverflowedEntriesGiveBoundsNotNaN) {
  RoundingScope rounding;
  const IntervalMatrixX s = symmetric_part(IntervalMatrixX::Identity(2, 2) * Interval(1e308));
  ASSERT_EQ(s(0, 0).upper(), std::numeric_limits<double>::infinity());
  const EigenvalueBounds b = symmetric_eigenvalue_bounds(s, 30);
  EXPECT_LE(b.min_lower, 1e308);  // the spectrum is {1e308}: both sides still enclose it
  EXPECT_GE(b.max_upper, 1e308);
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

// A quadratic matrix function M(d) = A + sum_k d_k B_k + sum_{k<=l} d_k d_l C_kl on a box of
// offsets: its second-order Taylor form about 0 is exact (gradient B_k, remainder C_kl d_k d_l).
struct QuadraticMatrixFunction {
  Eigen::MatrixXd a;
  std::vector<Eigen::MatrixXd> b, c;  // c in the order (0,0), (0,1), ..., (1,1), ...
  Eigen::MatrixXd at(const std::vector<double>& d) const {
    Eigen::MatrixXd m = a;
    std::size_t t = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      m += d[k] * b[k];
      for (std::size_t l = k; l < b.size(); ++l) m += d[k] * d[l] * c[t++];
    }
    return m;
  }
  TaylorMatrix taylor(const std::vector<double>& half_width) const {
    const auto interval = [](const Eigen::MatrixXd& m) { return IntervalMatrixX(m.cast<Interval>()); };
    TaylorMatrix tm{interval(a), {}, {}, {}, {}, {}};
    for (std::size_t k = 0; k < b.size(); ++k) {
      tm.gradient.push_back(interval(b[k]));
      tm.offsets.push_back(Interval(-half_width[k], half_width[k]));
    }
    std::size_t t = 0;
    for (std::size_t k = 0; k < b.size(); ++k)
      for (std::size_t l = k; l < b.size(); ++l) {
        tm.remainder_terms.push_back(interval(c[t++]));
        tm.remainder_coordinates.emplace_back(k, l);
        tm.remainder_multipliers.push_back(k == l ? sqr(tm.offsets[k]) : tm.offsets[k] * tm.offsets[l]);
      }
    return tm;
  }
};

Eigen::MatrixXd random_symmetric(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) m(i, j) = m(j, i) = u(rng);
  return m;
}

QuadraticMatrixFunction random_quadratic(std::mt19937_64& rng, int n, int dims) {
  QuadraticMatrixFunction f{random_symmetric(rng, n, 1.0), {}, {}};
  for (int k = 0; k < dims; ++k) f.b.push_back(random_symmetric(rng, n, 0.5));
  for (int t = 0; t < dims * (dims + 1) / 2; ++t) f.c.push_back(random_symmetric(rng, n, 0.2));
  return f;
}

TEST(VertexEigenvalueBounds, EncloseTheExtremesOverTheBox) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> t(-1.0, 1.0);
  int violations = 0, proven = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RoundingScope rounding;
    const int n = 1 + trial % 5, dims = 1 + trial % 3;
    const QuadraticMatrixFunction f = random_quadratic(rng, n, dims);
    std::vector<double> w(dims);
    for (auto& wk : w) wk = 0.3 * std::fabs(t(rng));
    const TaylorMatrix tm = f.taylor(w);
    const auto lo = vertex_eigenvalue_bounds(tm, EigenSide::kSmallest);
    const auto hi = vertex_eigenvalue_bounds(tm, EigenSide::kLargest);
    ASSERT_TRUE(lo && hi);
    proven += std::isfinite(lo->min_lower) && std::isfinite(hi->max_upper);
    for (int s = 0; s < 200; ++s) {
      std::vector<double> d(dims);
      for (int k = 0; k < dims; ++k) d[k] = s % 4 == 0 ? (t(rng) < 0 ? -w[k] : w[k]) : w[k] * t(rng);
      const Eigen::MatrixXd m = f.at(d);
      const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues();
      const double tol = 1e-13 * (1.0 + m.cwiseAbs().maxCoeff());
      if (ev[0] < lo->min_lower - tol || ev[n - 1] > hi->max_upper + tol) ++violations;
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_EQ(proven, 600 / 2);
}

// Two close eigenvalues moving linearly: the vertex bound is the exact minimum (at a vertex,
// by concavity), where bounding the box's enclosure at once loses |off-diagonal|^2 / gap.
TEST(VertexEigenvalueBounds, ExactForLinearVariationOfAClusteredSpectrum) {
  RoundingScope rounding;
  QuadraticMatrixFunction f{Eigen::Vector3d(0.01, 0.02, 1.0).asDiagonal(), {}, {}};
  Eigen::MatrixXd b(3, 3);
  b << 0.02, 0.3, 0.1, 0.3, -0.01, 0.2, 0.1, 0.2, 0.5;
  f.b.push_back(b);
  f.c.push_back(Eigen::MatrixXd::Zero(3, 3));
  const double w = 0.01;
  const auto lowest = [&](double d) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(f.at({d})).eigenvalues()[0];
  };
  const double exact = std::min(lowest(-w), lowest(w));
  const auto v = vertex_eigenvalue_bounds(f.taylor({w}), EigenSide::kSmallest);
  ASSERT_TRUE(v);
  EXPECT_LE(v->min_lower, exact);
  EXPECT_GT(v->min_lower, exact - 1e-12);

  CentredMatrix centred{IntervalMatrixX(f.a.cast<Interval>()), {IntervalMatrixX(b.cast<Interval>())}, {Interval(-w, w)},
                        IntervalMatrixX(f.a.cast<Interval>()) + IntervalMatrixX(b.cast<Interval>()) * Interval(-w, w)};
  const EigenvalueBounds c = symmetric_eigenvalue_bounds(centred, 30);
  EXPECT_LT(c.min_lower, exact - 1e-5);  // what the vertex form gains here
}

// A coordinate held at a point that is not the centre still moves the matrix: its term counts.
TEST(VertexEigenvalueBounds, ANonZeroPointOffsetStillShiftsTheMatrix) {
  RoundingScope rounding;
  const IntervalMatrixX centre = Eigen::MatrixXd(Eigen::Vector2d(1.0, 2.0).asDiagonal()).cast<Interval>();
  const IntervalMatrixX slope = Eigen::MatrixXd(Eigen::Vector2d(-1.0, 0.0).asDiagonal()).cast<Interval>();
  const TaylorMatrix t{centre, {slope}, {Interval(0.5)}, {}, {}, {}};
  const auto v = vertex_eigenvalue_bounds(t, EigenSide::kSmallest);  // lambda_min = 1 - 0.5
  ASSERT_TRUE(v);
  EXPECT_LE(v->min_lower, 0.5);
  EXPECT_GT(v->min_lower, 0.5 - 1e-12);
}

TEST(VertexEigenvalueBounds, RefusesTooManyVertices) {
  RoundingScope rounding;
  std::mt19937_64 rng(5);
  const QuadraticMatrixFunction f = random_quadratic(rng, 2, 9);
  EXPECT_FALSE(vertex_eigenvalue_bounds(f.taylor(std::vector<double>(9, 0.1)), EigenSide::kSmallest, 256));
  EXPECT_TRUE(vertex_eigenvalue_bounds(f.taylor(std::vector<double>(9, 0.1)), EigenSide::kSmallest, 512));
}

}  // namespace
}  // namespace fbv
