// Which form bounds lambda_min(H) on a box (src/problems/mass_matrix_constants.cpp): the
// second-order Taylor form for models of at most four coordinates, first-order above.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "fbv/problems/constant_problem.hpp"
#include "fbv/problems/matrix_eigen_objective.hpp"
#include "fbv/core/rounding.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv {
namespace {

std::filesystem::path model_file(const char* relative) {
  const char* dir = std::getenv("FBV_SOURCE_DIR");
  return std::filesystem::path(dir ? dir : ".") / "models" / relative;
}

// Half-width r about x = 0, the planar model's minimiser of lambda_min(H) (0.015421): the
// first-order form loses about 0.22 r^2 there (5.5e-4 at r = 0.05), the second-order form
// about 1e-5, so the lower bound is within 1e-4 only with the second-order form.
TEST(LambdaMinH, PlanarBoxAboutTheMinimiserIsBoundedToSecondOrder) {
  const RobotModel robot = load_robot_model(model_file("planar/model.yaml"));
  const ConstantProblem p = constant_problem(robot, ConstantId::kLambdaMinH);
  const int n = p.objective->dimension();
  bnb::Box box;
  for (int i = 0; i < n; ++i) box.push_back(Interval(-0.05, 0.05));
  bnb::Evaluation e;
  {
    RoundingScope rounding;
    e = p.objective->evaluate(box);
  }
  const double at_centre = p.objective->estimate(std::vector<double>(n, 0.0));
  EXPECT_LE(e.value.lower(), at_centre);
  EXPECT_GT(e.value.lower(), at_centre - 1e-4);
}

TEST(LambdaMinH, SecondOrderFormRefusesModelsAboveFourCoordinates) {
  auto constant = [](const auto& x) { return MatrixX<typename std::decay_t<decltype(x)>::Scalar>::Identity(5, 5); };
  using Objective = MatrixEigenObjective<decltype(constant)>;
  EXPECT_THROW(Objective(constant, 5, EigenQuantity::kSmallest, BoxConstraint{}, 2), std::invalid_argument);
  EXPECT_NO_THROW(Objective(constant, 5, EigenQuantity::kSmallest, BoxConstraint{}, 1));
  // The rover (six coordinates) is bounded first-order: constructing its problem does not throw.
  EXPECT_NO_THROW(constant_problem(load_robot_model(model_file("rover/model.yaml")), ConstantId::kLambdaMinH));
}

}  // namespace
}  // namespace fbv
