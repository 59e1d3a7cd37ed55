// The shipped rover (models/rover): it loads, its mass is the authors', double and interval
// evaluations agree, its data files are the authors' unchanged, and the wrist variant has the
// wrist active.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "fbv/core/rounding.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "test_models.hpp"

namespace fbv::test {
namespace {

constexpr int kStates = 200;

const RobotModel& rover() {
  static const RobotModel robot = load_robot_model(shipped_model("rover/model.yaml"));
  return robot;
}

std::string contents(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RoverModel, LoadsWithThePaperCoordinates) {
  std::vector<std::string> names;
  for (const auto& c : rover().coordinates) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"z", "pitch", "roll", "Joint_1", "Joint_2", "Joint_3"}));
  EXPECT_EQ(rover().n_passive, 3);
  EXPECT_EQ(rover().n_active, 3);
  ASSERT_EQ(rover().locked.size(), 1u);
  EXPECT_EQ(rover().locked[0].name, "Joint_4");
  EXPECT_EQ(rover().suspension.n, 3);
}

// authors_constants.csv: total_mass,26.371807929746517 (their floating-point sum of the URDF
// masses; the exact decimal sum is 26.371807929746514).
TEST(RoverModel, TotalMassIsTheAuthors) {
  const double authors = 26.371807929746517;
  EXPECT_NEAR(rover().total_mass.midpoint(), authors, 1e-12 * authors);
  EXPECT_LE(rover().total_mass.width(), 1e-12 * authors);
}

// At a point box the interval evaluation encloses the exact value, so the double evaluation
// lies inside up to its own rounding error.
TEST(RoverModel, DoubleDynamicsLieInPointIntervalEnclosures) {
  const ModelTpl<double> point = rover().rigid.cast<double>();
  DataTpl<double> data(point);
  Data enclosure(rover().rigid);
  StateSampler sampler(rover(), 7);
  RoundingScope rounding;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd x = sampler.state();
    VectorX<Interval> box(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) box[i] = Interval(x[i]);
    EXPECT_TRUE(encloses(mass_matrix(rover().rigid, enclosure, box), mass_matrix(point, data, x))) << x.transpose();
    const VectorX<Interval> g = gravity_vector(rover().rigid, enclosure, box);
    EXPECT_TRUE(encloses(MatrixX<Interval>(g), gravity_vector(point, data, x))) << x.transpose();
  }
}

TEST(RoverModel, DataFilesAreTheAuthorsUnchanged) {
  const auto shared = source_dir() / ".." / "shared" / "models" / "rover";
  if (!std::filesystem::exists(shared)) GTEST_SKIP() << shared << " is not present";
  for (const char* file : {"robot_controlsim_v3.urdf", "suspension_8legs.yaml", "authors_ros1_joints.yaml", "authors_constants.csv"}) {
    const std::string ours = contents(shipped_model("rover") / file), theirs = contents(shared / file);
    EXPECT_FALSE(ours.empty()) << file;
    EXPECT_TRUE(ours == theirs) << file << " differs from " << shared / file;
  }
}

TEST(RoverModel, WristVariantHasFourActiveJoints) {
  const RobotModel wrist = load_robot_model(shipped_model("rover/model-wrist.yaml"));
  EXPECT_EQ(wrist.n_active, 4);
  EXPECT_EQ(wrist.coordinates.back().name, "Joint_4");
  EXPECT_TRUE(wrist.locked.empty());
  // The same robot: only the wrist's treatment differs.
  EXPECT_EQ(wrist.total_mass.midpoint(), rover().total_mass.midpoint());
}

}  // namespace
}  // namespace fbv::test
