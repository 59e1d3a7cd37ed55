#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "fbv/core/dual.hpp"
#include "fbv/core/eigen.hpp"
#include "fbv/core/interval.hpp"

using fbv::Interval;

TEST(IntervalBasic, OneThirdHasWidth) {
  fbv::RoundingScope s;
  Interval t = Interval(1.0) / Interval(3.0);
  EXPECT_LT(t.lower(), t.upper());
}

TEST(IntervalBasic, RefusesWorkOutsideScope) {
  EXPECT_THROW((void)(Interval(1.0) + Interval::from_decimal("0.1")), fbv::RoundingError);
}

TEST(IntervalBasic, EigenLltIsAnIntervalCholesky) {
  fbv::RoundingScope s;
  Eigen::Matrix<Interval, 2, 2> a;
  a << Interval(4.0), Interval(1.0, 1.5), Interval(1.0, 1.5), Interval(3.0);
  EXPECT_EQ(a.llt().info(), Eigen::Success);
  a(1, 1) = Interval(0.1, 3.0);
  EXPECT_NE(a.llt().info(), Eigen::Success);
}

TEST(IntervalBasic, DualGradient) {
  fbv::RoundingScope s;
  using D = fbv::Dual<Interval, 2>;
  D x = D::variable(Interval(0.5, 0.6), 0), y = D::variable(Interval(2.0), 1);
  D f = sin(x) * y + sqr(x) / 2.0;
  EXPECT_TRUE(f.gradient()[1].contains(std::sin(0.55)));
}
