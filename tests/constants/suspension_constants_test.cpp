// k_K and k_B (src/problems/suspension_constants.cpp) on suspensions whose derivative norm is
// known in closed form: the counterexample of erratum 9, where the paper's (27) is below what
// (35) needs, and an entry with a kink, where the nested duals once picked the wrong branch.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fbv/constants/constants.hpp"
#include "model/test_models.hpp"

namespace fbv::test {
namespace {

ConstantsOptions tight() {
  ConstantsOptions o;
  o.relative_gap = 1e-6;
  o.max_boxes = 200'000;
  return o;
}

// The tiny model (passive z in [-0.1, 0.1], pitch in [-0.5, 0.5]) with this stiffness.
RobotModel tiny_with_stiffness(const ScratchDir& dir, const std::string& k11, const std::string& k12,
                               const std::string& k22) {
  std::string model = replaced(std::string(kTinyModel), "[\"2*k\", \"0\"]", "[\"" + k11 + "\", \"" + k12 + "\"]");
  model = replaced(model, "[\"0\", \"k*(1 + pitch^2)\"]", "[\"" + k12 + "\", \"" + k22 + "\"]");
  return load_robot_model(write_tiny_model(dir, model));
}

// Erratum 9: K_s = k0 I + c (x_1 + x_2) 11^T has dK_s/dx_k = c 11^T for both k, so
// ||sum_k v_k dK/dx_k|| = c |v_1 + v_2| ||11^T|| = 2c |v_1 + v_2|, at most 2 sqrt(2) c. The paper's
// (27), n_p max |dK_ij/dx_k| = 2c, is below it: not a bound of (35).
TEST(SuspensionConstants, DerivativeNormOfTheErratumCounterexampleIsTwoRootTwoC) {
  const ScratchDir dir;
  const RobotModel robot = tiny_with_stiffness(dir, "100 + 3*(z + pitch)", "3*(z + pitch)", "100 + 3*(z + pitch)");
  const CertifiedConstant k = certify_constant(robot, ConstantId::kKK, tight()), paper = certify_constant(robot, ConstantId::kKKPaper, tight());
  const double exact = 2 * std::sqrt(2.0) * 3;
  EXPECT_LE(k.lower, exact);
  EXPECT_GE(k.upper, exact);
  EXPECT_LE(k.upper - k.lower, 1e-5 * exact);
  EXPECT_LE(paper.lower, 6.0);
  EXPECT_GE(paper.upper, 6.0);
  EXPECT_LT(paper.upper, exact) << "the paper's form would have been a valid bound here";
}

// A kink inside the domain: K22 = kL^2/2 (1 + |q| + q) (the planar repro, here on
// pitch in [-0.5, 0.5]) has dK22/dpitch = 0 below 0 and 2 * 50 = 100 above: ||DK|| = 100. With
// the old nested-dual kink rule the search certified the slope of one branch only.
TEST(SuspensionConstants, AKinkedEntryIsBoundedByItsSteeperSide) {
  const ScratchDir dir;
  const RobotModel robot = tiny_with_stiffness(dir, "200", "0", "50*(1 + abs(pitch) + pitch)");
  const CertifiedConstant k = certify_constant(robot, ConstantId::kKK, tight());
  EXPECT_GE(k.upper, 100.0);
  EXPECT_LE(k.lower, 100.0);
  EXPECT_GE(k.lower, 100.0 * (1 - 1e-6));
}

// k_B sees only the symmetric part of dB_s/dx: a skew damping term adds nothing to it (and
// enters the conditions through max_skew_B_s instead).
TEST(SuspensionConstants, DampingSlopeNormIsOfTheSymmetricPart) {
  const ScratchDir dir;
  std::string model = replaced(std::string(kTinyModel), "[\"10\", \"0\"]", "[\"10 + 4*pitch\", \"7*pitch\"]");
  model = replaced(model, "[\"0\", \"5\"]", "[\"-7*pitch\", \"5\"]");
  const RobotModel robot = load_robot_model(write_tiny_model(dir, model));
  const CertifiedConstant b = certify_constant(robot, ConstantId::kKB, tight());
  EXPECT_LE(b.lower, 4.0);
  EXPECT_GE(b.upper, 4.0);
  EXPECT_GE(b.lower, 4.0 * (1 - 1e-5));
}

}  // namespace
}  // namespace fbv::test
