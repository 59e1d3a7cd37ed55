// The eigenvalue objectives' evaluation on boxes (include/fbv/problems/matrix_eigen_objective.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "fbv/problems/matrix_eigen_objective.hpp"
#include "fbv/core/rounding.hpp"

namespace fbv {
namespace {

// An entry whose affine centre is not finite (an overflow) leaves no eigenbasis: the eigenvalue bounds fall back to
// Gershgorin's discs, which carry no sensitivities. The affine-only form must then give no
// gradient (the search bisects the widest side) instead of reading sensitivities that are not
// there, and its bound must still hold.
TEST(MatrixEigenObjective, AffineFormWithoutAnEigenbasisGivesNoGradient) {
  auto overflowing = [](const auto& x) {
    using S = typename std::decay_t<decltype(x)>::Scalar;
    MatrixX<S> m(2, 2);
    S unbounded;
    if constexpr (std::is_same_v<S, Affine>)
      unbounded = Affine::from_terms(INFINITY, std::vector<double>{1.0}, 0.0);
    else if constexpr (std::is_same_v<S, Interval>)
      unbounded = Interval::entire();
    else
      unbounded = S(INFINITY);
    m << unbounded, S(0.0), S(0.0), x[0];
    return m;
  };
  MatrixEigenObjective<decltype(overflowing), MatrixForms::kAffine> objective(overflowing, 1, EigenQuantity::kLargest);
  bnb::Evaluation e;
  {
    RoundingScope rounding;
    e = objective.evaluate(bnb::Box{Interval(1.0, 2.0)});
  }
  EXPECT_TRUE(e.gradient.empty());
  EXPECT_EQ(e.value.upper(), INFINITY);
}

}  // namespace
}  // namespace fbv
