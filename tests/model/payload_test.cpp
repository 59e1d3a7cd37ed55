// Payloads: the `payload:` and `link_override:` blocks (errors with file:line), and the interval
// model over a payload range enclosing the model at every admissible payload, sampled.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "fbv/core/rounding.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/io/input_error.hpp"
#include "test_models.hpp"

namespace fbv::test {
namespace {

constexpr std::string_view kTinyPayload =
    "payload:\n"
    "  link: hand\n"
    "  mass: [0.1, 0.8]\n"
    "  com: [[0.02, 0.06], [-0.01, 0.01], 0]\n"
    "  inertia: {radius: 0.05}\n";

std::string tiny_with(std::string_view block) { return std::string(kTinyModel) + std::string(block); }

InputError error_of(std::string_view model_text) {
  const ScratchDir dir;
  const auto model = write_tiny_model(dir, model_text);
  try {
    load_robot_model(model);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, model.string()) << e.what();
    return e;
  }
  ADD_FAILURE() << "loaded without an error:\n" << model_text;
  return InputError({}, "");
}

void expect_payload_error(std::string_view from, std::string_view to, std::string_view says) {
  const std::string text = tiny_with(replaced(std::string(kTinyPayload), from, to));
  const InputError e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, to)) << e.what();
  EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
}

TEST(PayloadErrors, UnknownLink) { expect_payload_error("link: hand", "link: palm", "no link 'palm'"); }
TEST(PayloadErrors, NegativeMass) { expect_payload_error("mass: [0.1, 0.8]", "mass: [-0.1, 0.8]", "negative payload mass"); }
TEST(PayloadErrors, EmptyMassRange) { expect_payload_error("mass: [0.1, 0.8]", "mass: [0.8, 0.1]", "empty"); }
TEST(PayloadErrors, EmptyComRange) {
  expect_payload_error("[-0.01, 0.01]", "[0.01, -0.01]", "empty");
}
TEST(PayloadErrors, NaN) { expect_payload_error("mass: [0.1, 0.8]", "mass: [0.1, .nan]", "not a finite number"); }
TEST(PayloadErrors, ComNotThreeEntries) { expect_payload_error("[-0.01, 0.01], 0]", "[-0.01, 0.01]]", "three entries"); }
TEST(PayloadErrors, NegativeRadius) { expect_payload_error("{radius: 0.05}", "{radius: -0.05}", "negative radius"); }
TEST(PayloadErrors, NonPsdTensor) {
  expect_payload_error("{radius: 0.05}", "{ixx: 0.001, iyy: 0.001, izz: 0.001, ixy: 0.01}", "not positive semi-definite");
}
TEST(PayloadErrors, UnknownKey) { expect_payload_error("link: hand", "lnk: hand", "lnk"); }
TEST(PayloadErrors, LinkFixedToTheWorld) {
  // Without passive joints the root link is the world: a payload there moves nothing.
  std::string text = replaced(std::string(kTinyModel), "passive:\n  - {name: z, type: prismatic, axis: [0, 0, 1], range: [-0.1, 0.1]}\n  - {name: pitch, type: revolute, axis: [0, 1, 0], range: [-0.5, 0.5]}\n", "");
  text = text.substr(0, text.find("preload:"));
  text += replaced(std::string(kTinyPayload), "link: hand", "link: base");
  const InputError e = error_of(text);
  EXPECT_NE(std::string(e.what()).find("fixed to the world"), std::string::npos) << e.what();
}
TEST(LinkOverrideErrors, UnknownLinkAndNegativeMass) {
  const std::string block = "link_override:\n  hand: {mass: 0.5, com: [0, 0, 0], inertia: {ixx: 0.001, iyy: 0.001, izz: 0.001}}\n";
  const std::string unknown = tiny_with(replaced(block, "hand:", "palm:"));
  EXPECT_EQ(error_of(unknown).where().line, line_of(unknown, "palm:"));
  const std::string negative = tiny_with(replaced(block, "mass: 0.5", "mass: -0.5"));
  EXPECT_NE(std::string(error_of(negative).what()).find("negative mass"), std::string::npos);
}

class PayloadModel : public ::testing::Test {
 protected:
  void SetUp() override {
    tiny_ = write_tiny_model(dir_, tiny_with(kTinyPayload));
    robot_ = load_robot_model(tiny_);
  }
  ScratchDir dir_;
  std::filesystem::path tiny_;
  RobotModel robot_;
};

bool same_inertia(const Inertia<Interval>& a, const Inertia<Interval>& b) {
  bool same = a.mass == b.mass;
  for (int i = 0; i < 3; ++i) {
    same = same && a.first_moment[i] == b.first_moment[i];
    for (int j = 0; j < 3; ++j) same = same && a.rotational(i, j) == b.rotational(i, j);
  }
  return same;
}

TEST_F(PayloadModel, ZeroMassPayloadIsTheModelWithout) {
  const RobotModel without = load_robot_model(write_tiny_model(dir_, kTinyModel));
  const std::string zero = replaced(replaced(std::string(kTinyPayload), "[0.1, 0.8]", "0"), "{radius: 0.05}", "{radius: 0}");
  const RobotModel with_zero = load_robot_model(write_tiny_model(dir_, tiny_with(zero)));
  ASSERT_EQ(without.rigid.bodies.size(), with_zero.rigid.bodies.size());
  for (std::size_t i = 0; i < without.rigid.bodies.size(); ++i)
    EXPECT_TRUE(same_inertia(without.rigid.bodies[i], with_zero.rigid.bodies[i])) << "body " << i;
}

// A zero-width payload is its own only candidate, and the model at it is the model itself.
TEST_F(PayloadModel, PointPayloadIsItsOnlyCandidate) {
  const std::string point = replaced(replaced(std::string(kTinyPayload), "[0.1, 0.8]", "0.3"), "[[0.02, 0.06], [-0.01, 0.01], 0]",
                                     "[0.04, 0, 0]");
  const RobotModel robot = load_robot_model(write_tiny_model(dir_, tiny_with(point)));
  ASSERT_FALSE(robot.payload->is_point());  // a radius bound is a range of inertias
  const std::string fixed = replaced(point, "{radius: 0.05}", "{ixx: 0.0002, iyy: 0.0003, izz: 0.0004}");
  const RobotModel fixed_robot = load_robot_model(write_tiny_model(dir_, tiny_with(fixed)));
  ASSERT_TRUE(fixed_robot.payload->is_point());
  const auto candidates = payload_candidates(*fixed_robot.payload);
  ASSERT_EQ(candidates.size(), 1u);
  const RobotModel at = at_payload(fixed_robot, candidates[0]);
  for (std::size_t i = 0; i < at.rigid.bodies.size(); ++i)
    EXPECT_TRUE(same_inertia(at.rigid.bodies[i], fixed_robot.rigid.bodies[i])) << "body " << i;
  EXPECT_EQ(at.total_mass, fixed_robot.total_mass);
}

TEST_F(PayloadModel, TotalMassAndCandidates) {
  EXPECT_LE(robot_.total_mass.lower(), 3.6);
  EXPECT_GE(robot_.total_mass.upper(), 4.3);
  // 2 masses x 2 x 2 x 1 COM corners x {point mass, spherical shell}.
  const auto candidates = payload_candidates(*robot_.payload);
  EXPECT_EQ(candidates.size(), 16u);
  for (std::size_t k = 0; k < candidates.size(); ++k)
    EXPECT_EQ(recorded_candidate(witness_entries(candidates, static_cast<int>(k))), static_cast<int>(k));
}

// A random admissible payload: mass and COM uniform in their ranges, inertia about the COM a
// random rotation of principal moments in [0, 0.99 m rho^2] (a mass within rho of its COM).
PayloadPoint random_payload(const Payload& p, std::mt19937_64& rng) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const double m = uniform(p.mass.hull().lower(), p.mass.hull().upper());
  PayloadPoint point;
  point.mass = Interval(m);
  for (int k = 0; k < 3; ++k) point.com[k] = Interval(uniform(p.com[k].hull().lower(), p.com[k].hull().upper()));
  const double r = 0.99 * m * p.radius.lower() * p.radius.lower();
  const Eigen::Matrix3d frame = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
  const Eigen::Vector3d moments(uniform(0, r), uniform(0, r), uniform(0, r));
  const Eigen::Matrix3d tensor = frame * moments.asDiagonal() * frame.transpose();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) point.rotational(i, j) = Interval(0.5 * (tensor(i, j) + tensor(j, i)));
  return point;
}

template <class S>
std::vector<MatrixX<S>> quantities(const RobotModel& robot, const ModelTpl<S>& rigid, const VectorX<S>& x, const VectorX<S>& xd) {
  DataTpl<S> data(rigid);
  return {mass_matrix(rigid, data, x), MatrixX<S>(effective_gravity<S>(robot, rigid, x)), gravity_jacobian(rigid, x),
          MatrixX<S>(coriolis_times_velocity(rigid, data, x, xd))};
}

// Property: at random states x random admissible payloads, H, g_eff, dg/dx and C(x,xd)xd of the
// robot carrying that payload lie in the enclosures of the payload-range model: the interval
// model at the payload (exact inclusion) and the double model (up to its rounding).
void expect_payload_range_encloses(const RobotModel& robot, int states, int payloads) {
  std::mt19937_64 rng(6);
  StateSampler sampler(robot, 4);
  const char* names[] = {"H", "g_eff", "dg/dx", "C(x,xd)xd"};
  for (int s = 0; s < states; ++s) {
    const Eigen::VectorXd x = sampler.state(), xd = sampler.velocity(2.0);
    RoundingScope rounding;
    const VectorX<Interval> xi = x.cast<Interval>(), xdi = xd.cast<Interval>();
    const auto hull = quantities<Interval>(robot, robot.rigid, xi, xdi);
    for (int p = 0; p < payloads; ++p) {
      const RobotModel loaded = at_payload(robot, random_payload(*robot.payload, rng));
      const auto inner = quantities<Interval>(loaded, loaded.rigid, xi, xdi);
      const ModelTpl<double> point = loaded.rigid.cast<double>();
      const auto at_point = quantities<double>(loaded, point, x, xd);
      for (std::size_t q = 0; q < hull.size(); ++q) {
        ASSERT_TRUE(contains(hull[q], inner[q])) << names[q] << " at state " << s << ", payload " << p;
        ASSERT_TRUE(encloses(hull[q], at_point[q])) << names[q] << " at state " << s << ", payload " << p;
      }
    }
  }
}

TEST_F(PayloadModel, RangeEnclosesEveryAdmissiblePayloadTiny) { expect_payload_range_encloses(robot_, 50, 20); }

TEST(PayloadRover, RangeEnclosesEveryAdmissiblePayload) {
  expect_payload_range_encloses(load_robot_model(shipped_model("rover/model-payload.yaml")), 30, 20);
}

// The authors' point variants replace Link_4's data: the total mass grows by exactly the payload.
TEST(PayloadRover, AuthorsVariantsAddTheirPayloadMass) {
  const RobotModel base = load_robot_model(shipped_model("rover/model-small-passive.yaml"));
  for (const auto& [file, payload] : {std::pair{"rover/model-payload-1.2kg.yaml", 1.2}, std::pair{"rover/model-payload-2.4kg.yaml", 2.4}}) {
    const RobotModel variant = load_robot_model(shipped_model(file));
    EXPECT_NEAR(variant.total_mass.midpoint() - base.total_mass.midpoint(), payload, 1e-9) << file;
    EXPECT_FALSE(variant.payload);
  }
}

}  // namespace
}  // namespace fbv::test
