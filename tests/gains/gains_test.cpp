// Gains input: the fbverify format (scalar / diagonal / full matrices, joint order, exact
// symmetry), ROS 1 and ROS 2 controller files mapped by joint name (the authors' real file
// among them), the lint rules, and bad input that must be refused with file and line.
#include "fbv/gains/gains.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "fbv/io/input_error.hpp"

namespace {

namespace fs = std::filesystem;
using fbv::Gains;
using fbv::InputError;
using fbv::Interval;
using fbv::LintFinding;
using fbv::RobotModel;
using Severity = LintFinding::Severity;

fs::path source_dir() {
  if (const char* dir = std::getenv("FBV_SOURCE_DIR")) return dir;
  return fs::path(__FILE__).parent_path().parent_path().parent_path();
}
fs::path data(const std::string& name) { return source_dir() / "tests/gains/data" / name; }

const RobotModel& rover() {
  static const RobotModel m = fbv::load_robot_model(source_dir() / "models/rover/model.yaml");
  return m;
}
const RobotModel& rover_wrist() {
  static const RobotModel m = fbv::load_robot_model(source_dir() / "models/rover/model-wrist.yaml");
  return m;
}
const RobotModel& planar() {
  static const RobotModel m = fbv::load_robot_model(source_dir() / "models/planar/model.yaml");
  return m;
}

// Writes `yaml` to a file of its own for the running test (line 1 is the first line of `yaml`).
fs::path write(const std::string& yaml, const std::string& name = "gains.yaml") {
  const auto* test = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / "fbv_gains_test" / test->test_suite_name() / test->name();
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << yaml;
  return file;
}

// load_gains must throw an InputError whose message starts with "file:line:" (just "file:" for
// line 0) and contains `text`.
void expect_refused(const fs::path& file, const RobotModel& model, int line, const std::string& text = "") {
  try {
    fbv::load_gains(file, model);
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::string where = file.string() + (line > 0 ? ":" + std::to_string(line) + ":" : ":");
    EXPECT_EQ(what.rfind(where, 0), 0u) << what;
    EXPECT_NE(what.find(text), std::string::npos) << what;
    return;
  }
  ADD_FAILURE() << file << " was accepted";
}

int count(const Gains& g, Severity severity, const std::string& text) {
  int n = 0;
  for (const auto& f : g.lint) n += f.severity == severity && f.message.find(text) != std::string::npos;
  return n;
}

// The single finding containing `text`, which must have this severity and line.
void expect_finding(const Gains& g, Severity severity, const std::string& text, int line) {
  int found = 0;
  for (const auto& f : g.lint) {
    if (f.message.find(text) == std::string::npos) continue;
    ++found;
    EXPECT_EQ(f.severity, severity) << f.message;
    EXPECT_EQ(f.line, line) << f.message;
    EXPECT_EQ(f.file, g.file.string());
  }
  EXPECT_EQ(found, 1) << "findings containing '" << text << "'";
}

std::string all_lint(const Gains& g) {
  std::string s;
  for (const auto& f : g.lint) s += std::to_string(f.line) + ": " + f.message + "\n";
  return s;
}

bool encloses(const Interval& x, const char* decimal) { return x == Interval::from_decimal(decimal); }

bool diagonal(const fbv::IntervalMatrixX& m, const char* decimal) {
  for (int a = 0; a < m.rows(); ++a)
    for (int b = 0; b < m.cols(); ++b)
      if (!(a == b ? encloses(m(a, b), decimal) : m(a, b) == Interval(0.0))) return false;
  return true;
}

const std::string kPlanarModel = "model: " + (source_dir() / "models/planar/model.yaml").string() + "\n";

// ---- fbverify format -------------------------------------------------------------------

TEST(FbverifyGains, PaperGainsInAllThreeForms) {
  const Gains g = fbv::load_gains(data("rover_paper.yaml"), rover());
  EXPECT_EQ(g.format, "fbverify");
  ASSERT_TRUE(g.alpha);
  EXPECT_TRUE(encloses(*g.alpha, "0.5"));
  ASSERT_EQ(g.K_P.rows(), 3);
  ASSERT_EQ(g.K_P.cols(), 3);
  EXPECT_TRUE(diagonal(g.K_P, "70.369"));
  EXPECT_FALSE(g.K_P(0, 0).is_point());  // 70.369 is no double: enclosed, not rounded
  EXPECT_TRUE(diagonal(g.K_I, "25"));
  EXPECT_TRUE(diagonal(g.K_D, "13"));
  EXPECT_TRUE(g.lint.empty()) << all_lint(g);
}

TEST(FbverifyGains, ModelPathRelativeToTheGainsFileOrAbsolute) {
  const auto relative = fbv::model_path_of_gains(data("rover_paper.yaml"));
  ASSERT_TRUE(relative);
  EXPECT_EQ(fs::weakly_canonical(*relative), fs::weakly_canonical(source_dir() / "models/rover/model.yaml"));
  const auto absolute = fbv::model_path_of_gains(write(kPlanarModel + "K_P: 1\nK_I: 1\nK_D: 1\n"));
  ASSERT_TRUE(absolute);
  EXPECT_EQ(*absolute, source_dir() / "models/planar/model.yaml");
}

TEST(FbverifyGains, MissingModelIsForTheCallerToDecide) {
  const fs::path file = write("K_P: 10\nK_I: 1\nK_D: 2\n");
  EXPECT_FALSE(fbv::model_path_of_gains(file));
  const Gains g = fbv::load_gains(file, planar());
  EXPECT_FALSE(g.alpha);
  EXPECT_TRUE(diagonal(g.K_P, "10"));
  EXPECT_FALSE(fbv::model_path_of_gains(source_dir() / "models/rover/authors_ros1_joints.yaml"));
}

TEST(FbverifyGains, NotesAModelOtherThanTheOneCertified) {
  const fs::path file = write("model: " + (source_dir() / "models/rover/model.yaml").string() +
                              "\nK_P: 10\nK_I: 1\nK_D: 2\n");
  expect_finding(fbv::load_gains(file, planar()), Severity::kNote, "the certificate is about the latter", 1);
}

TEST(FbverifyGains, JointsReorderRowsAndColumnsIntoModelOrder) {
  const Gains g = fbv::load_gains(write("joints: [q_B, q_A]\nK_P: [[3, 1], [1, 2]]\nK_I: [5, 7]\nK_D: 1\n"), planar());
  EXPECT_TRUE(encloses(g.K_P(0, 0), "2"));  // q_A
  EXPECT_TRUE(encloses(g.K_P(1, 1), "3"));  // q_B
  EXPECT_TRUE(encloses(g.K_P(0, 1), "1"));
  EXPECT_TRUE(encloses(g.K_I(0, 0), "7"));
  EXPECT_TRUE(encloses(g.K_I(1, 1), "5"));
}

TEST(FbverifyGains, SymmetryIsExactAsDecimalsNotAsEnclosures) {
  const Gains g = fbv::load_gains(
      write("K_P: [[2, 1.0], [1e0, 3]]\nK_I: [[1, 1/3], [1/3, 1]]\nK_D: [[1, 0.50], [5e-1, 1]]\n"), planar());
  EXPECT_TRUE(encloses(g.K_P(1, 0), "1"));
  EXPECT_TRUE(g.K_I(0, 1).contains(1.0 / 3.0));
  // Both decimals have the same enclosure, yet the matrix is not symmetric.
  ASSERT_EQ(Interval::from_decimal("0.1"), Interval::from_decimal("0.1000000000000000001"));
  expect_refused(write("K_P: [[2, 0.1], [0.1000000000000000001, 3]]\nK_I: 1\nK_D: 1\n"), planar(), 1,
                 "not symmetric");
}

TEST(FbverifyGains, NonSymmetricMatrixIsBadInput) {
  expect_refused(write("K_P: 1\nK_I: 1\nK_D:\n  - [4, 1]\n  - [2, 4]\n"), planar(), 5,
                 "K_D is not symmetric: K_D[1][0] = 2 but K_D[0][1] = 1");
}

TEST(FbverifyGains, WrongSizesAreBadInput) {
  expect_refused(write("K_P: [1, 2]\nK_I: 1\nK_D: 1\n"), rover(), 1, "lists 2 numbers");
  expect_refused(write("K_P: 1\nK_I: [[1, 0], [0, 1]]\nK_D: 1\n"), rover(), 2, "has 2 rows");
  expect_refused(write("K_P: 1\nK_I: 1\nK_D: [[1, 0], [0]]\n"), planar(), 3, "row 1 of K_D has 1 entries");
  expect_refused(write("K_P: [1, [2]]\nK_I: 1\nK_D: 1\n"), planar(), 1, "must be a number");
  expect_refused(write("K_P: {a: 1}\nK_I: 1\nK_D: 1\n"), planar(), 1, "must be a number");
}

TEST(FbverifyGains, JointsMustBeTheActiveJoints) {
  const std::string gains = "K_P: 1\nK_I: 1\nK_D: 1\n";
  expect_refused(write("joints: [Joint_1, Joint_4, Joint_2]\n" + gains), rover(), 1, "Joint_4 is locked in the model at 0");
  expect_refused(write("joints: [Joint_1, Joint_9, Joint_2]\n" + gains), rover(), 1, "Joint_9 is not a joint of the model");
  expect_refused(write("joints: [z, Joint_1, Joint_2]\n" + gains), rover(), 1, "z is a passive coordinate");
  expect_refused(write("joints: [Joint_1, Joint_1, Joint_2]\n" + gains), rover(), 1, "listed twice");
  expect_refused(write("joints: [Joint_1, Joint_2]\n" + gains), rover(), 1, "every active joint");
}

TEST(FbverifyGains, UnknownAndDuplicatedKeysAreBadInput) {
  expect_refused(write("K_P: 1\nK_I: 1\nK_D: 1\nK_p: 2\n"), planar(), 4, "unknown key `K_p`");
  expect_refused(write("K_P: 1\nK_I: 1\nK_D: 1\nK_P: 2\n"), planar(), 4, "appears twice");
  expect_refused(write("K_P: 1\nK_D: 1\n"), planar(), 1, "missing key `K_I:`");
}

TEST(FbverifyGains, NonFiniteOrNonNumbersAreBadInput) {
  for (const char* bad : {".nan", "nan", "inf", ".inf", "-.inf", "1e999", "seventy", "\"\"", "~", "1/0", "[1, .nan]"}) {
    SCOPED_TRACE(bad);
    expect_refused(write(std::string("K_P: 1\nK_I: ") + bad + "\nK_D: 1\n"), planar(), 2);
  }
  expect_refused(write("K_P: 1\nK_I: 1\nK_D:\n  - [1, 0]\n  - [0, abc]\n"), planar(), 5);
}

// Issue 19 #5: K_D 1e308 overflowed the eigenvalue bounds into NaN (exit 4); 1e200 gave "not
// certified" from bounds that had left the doubles.
TEST(FbverifyGains, GainsBeyondThePhysicalCapAreBadInput) {
  expect_refused(write("K_P: 1\nK_I: 1\nK_D: 1e308\n"), planar(), 3, "K_D = 1e308 is beyond 1e+12");
  expect_refused(write("K_P: [1, -2e12]\nK_I: 1\nK_D: 1\n"), planar(), 1, "K_P[1] = -2e12 is beyond");
  expect_refused(write("K_P: 1\nK_I: [[1, 1e13], [1e13, 1]]\nK_D: 1\n"), planar(), 2, "K_I[0][1] = 1e13 is beyond");
  expect_refused(write("alpha: 1e13\nK_P: 1\nK_I: 1\nK_D: 1\n"), planar(), 1, "alpha = 1e13 is beyond");
  expect_refused(write("alpha: 1e-13\nK_P: 1\nK_I: 1\nK_D: 1\n"), planar(), 1, "above 1e-12");
  EXPECT_NO_THROW(fbv::load_gains(write("K_P: 1e12\nK_I: 1\nK_D: -1e12\n"), planar()));
}

// Issue 19 #4: a key that is itself a mapping was a yaml-cpp "bad conversion" (exit 4).
TEST(FbverifyGains, KeysThatAreNotNamesAreBadInput) {
  expect_refused(write("K_P: 1\nK_I: 1\nK_D: 1\n? {a: 1}\n: 2\n"), planar(), 4, "a key must be a plain name");
  expect_refused(write("? [a]\n: {type: x, joint: q_A}\n"), planar(), 1, "a key must be a plain name");
}

TEST(FbverifyGains, MalformedYamlIsBadInput) {
  expect_refused(write("K_P: [1, 2\nK_I: 1\n"), planar(), 2, "malformed YAML");
  expect_refused(write("K_P: 1\n  K_I: : 1\n"), planar(), 2, "malformed YAML");
  expect_refused(write("- 1\n- 2\n"), planar(), 1, "must be a mapping");
  expect_refused(write(""), planar(), 0, "must be a mapping");
  EXPECT_THROW(fbv::model_path_of_gains(write("K_P: [1, 2\n")), InputError);
  expect_refused(source_dir() / "tests/gains/data/no-such-file.yaml", planar(), 0, "cannot read");
}

TEST(FbverifyGains, AlphaMustBePositive) {
  expect_refused(write("alpha: 0\nK_P: 1\nK_I: 1\nK_D: 1\n"), planar(), 1, "alpha must be positive");
  expect_refused(write("alpha: -0.5\nK_P: 1\nK_I: 1\nK_D: 1\n"), planar(), 1, "alpha must be positive");
  EXPECT_TRUE(fbv::load_gains(write("alpha: 1/2\nK_P: 1\nK_I: 1\nK_D: 1\n"), planar()).alpha->contains(0.5));
}

// Definiteness is the conditions' verdict ("not certified"), not bad input: load and warn.
TEST(FbverifyGains, MatricesThatAreNotPositiveDefiniteLoadWithAWarning) {
  Gains g = fbv::load_gains(write("K_P: 10\nK_I: 0\nK_D: 1\n"), planar());
  EXPECT_TRUE(diagonal(g.K_I, "0"));
  expect_finding(g, Severity::kWarning, "K_I is not positive definite", 2);
  g = fbv::load_gains(write("K_P: 10\nK_I: [1, 0]\nK_D: [[1, 2], [2, 1]]\n"), planar());
  expect_finding(g, Severity::kWarning, "K_I is not positive definite", 2);
  expect_finding(g, Severity::kWarning, "K_D is not positive definite", 3);
  g = fbv::load_gains(write("K_P: -10\nK_I: 1\nK_D: 1\n"), planar());
  expect_finding(g, Severity::kWarning, "K_P is not positive definite", 1);
  EXPECT_EQ(g.lint.size(), 1u) << all_lint(g);
}

// ---- ROS 1 -----------------------------------------------------------------------------

TEST(Ros1Gains, AuthorsFileLoadsForTheLockedWristModel) {
  const Gains g = fbv::load_gains(source_dir() / "models/rover/authors_ros1_joints.yaml", rover());
  EXPECT_EQ(g.format, "ros1");
  EXPECT_FALSE(g.alpha);
  ASSERT_EQ(g.K_P.rows(), 3);
  EXPECT_TRUE(diagonal(g.K_P, "70.369"));
  EXPECT_TRUE(diagonal(g.K_I, "0"));  // the PD that runs (IntegralClampedToZeroIsThePdThatRuns)
  EXPECT_TRUE(diagonal(g.K_D, "13"));
  // No i_clamp: control_toolbox clamps the integral term to [0, 0], the arm runs a PD.
  for (const auto& [joint, line] : {std::pair{"Joint_1", 74}, {"Joint_2", 78}, {"Joint_3", 82}})
    expect_finding(g, Severity::kWarning,
                   std::string("the integral term of ") + joint + " is clamped to [0, 0] (`i_clamp` is not set", line);
  expect_finding(g, Severity::kNote, "`joint4_velocity_controller` is ignored: Joint_4 is locked in the model", 85);
  expect_finding(g, Severity::kNote, "`leg1_position_controller` is ignored: joint_leg1 is not a joint", 10);
  EXPECT_EQ(count(g, Severity::kNote, "is ignored"), 17) << all_lint(g);  // 8 legs, 8 wheels, Joint_4
  EXPECT_EQ(g.lint.size(), 20u) << all_lint(g);
}

// The controller that runs: without `i_clamp` control_toolbox clamps the integral term to 0, so
// the file configures a PD; K_I is 0 on those joints unless --assume-integral asks for the PID
// of the `i:` values.
TEST(Ros1Gains, IntegralClampedToZeroIsThePdThatRuns) {
  const fs::path file = source_dir() / "models/rover/authors_ros1_joints.yaml";
  const Gains pd = fbv::load_gains(file, rover());
  EXPECT_EQ(pd.integral_off, (std::vector<std::string>{"Joint_1", "Joint_2", "Joint_3"}));
  EXPECT_TRUE(diagonal(pd.K_I, "0"));
  expect_finding(pd, Severity::kWarning, "the verdict is on that controller (K_I = 0 for Joint_1, which (45) excludes)", 74);
  const Gains pid = fbv::load_gains(file, rover(), {.assume_integral = true});
  EXPECT_TRUE(pid.integral_off.empty());
  EXPECT_TRUE(pid.assume_integral);
  EXPECT_TRUE(diagonal(pid.K_I, "25"));
  EXPECT_EQ(count(pid, Severity::kWarning, "--assume-integral: the verdict is on the PID of `i:`"), 3) << all_lint(pid);
}

TEST(Ros1Gains, AuthorsFileRefusedWhenTheWristIsActive) {
  expect_refused(source_dir() / "models/rover/authors_ros1_joints.yaml", rover_wrist(), 84,
                 "controller `joint4_velocity_controller` drives active joint Joint_4 but is a "
                 "velocity_controllers/JointVelocityController");
}

const std::string kArm =
    "joint1_position_controller:\n"                         // 1
    "  type: effort_controllers/JointPositionController\n"  // 2
    "  joint: q_A\n"                                        // 3
    "  pid: {p: 100, i: 5, d: 10, i_clamp: 2}\n";           // 4
const std::string kSecondJoint =
    "joint2_position_controller:\n"                         // 5
    "  type: effort_controllers/JointPositionController\n"  // 6
    "  joint: q_B\n";                                       // 7, then its PID on line 8

Gains second_joint_pid(const std::string& pid) {
  return fbv::load_gains(write(kArm + kSecondJoint + "  pid: " + pid + "\n"), planar());
}

TEST(Ros1Gains, IntegralClampAsControlToolboxAppliesIt) {
  Gains g = second_joint_pid("{p: 100, i: 5, d: 10, i_clamp: 0}");
  expect_finding(g, Severity::kWarning, "the integral term of q_B is clamped to [0, 0]: integral action is off", 8);
  expect_finding(g, Severity::kNote, "the integral term of q_A is clamped to [-2, 2]: a saturation", 4);
  EXPECT_EQ(g.lint.size(), 2u) << all_lint(g);

  // One bound alone: the other keeps -+|i_clamp| = 0, so the integral pushes one way only.
  g = second_joint_pid("{p: 100, i: 5, d: 10, i_clamp_min: -3}");
  expect_finding(g, Severity::kWarning, "the integral term of q_B is clamped to [-3, 0]: it can push one way only", 8);
  g = second_joint_pid("{p: 100, i: 5, d: 10, i_clamp_max: 5}");
  expect_finding(g, Severity::kWarning, "the integral term of q_B is clamped to [0, 5]: it can push one way only", 8);

  // Magnitudes are taken: sign slips do not turn the clamp around.
  g = second_joint_pid("{p: 100, i: 5, d: 10, i_clamp_min: 4, i_clamp_max: -.inf}");
  expect_finding(g, Severity::kNote, "the integral term of q_B is clamped to [-4, inf]", 8);

  // Without integral gain there is no integral action to lose: only K_I's definiteness.
  g = second_joint_pid("{p: 100, i: 0, d: 10}");
  expect_finding(g, Severity::kWarning, "K_I is not positive definite (i = 0 for q_B)", 8);
  EXPECT_EQ(count(g, Severity::kWarning, "clamped"), 0) << all_lint(g);
}

TEST(Ros1Gains, AntiwindupIsNotedAsOutsideTheTheorem) {
  const Gains g = second_joint_pid("{p: 100, i: 5, d: 10, i_clamp: 1, antiwindup: true}");
  expect_finding(g, Severity::kNote, "`antiwindup: true`: anti-windup alters the integral", 8);
  EXPECT_EQ(count(second_joint_pid("{p: 1, i: 1, d: 1, i_clamp: 1, antiwindup: false}"), Severity::kNote, "antiwindup"), 0);
}

TEST(Ros1Gains, UnknownPidKeysAndDefaultsAreReported) {
  const Gains g = second_joint_pid("{p: 100, i: 0.0, i_clmap: 1}");
  expect_finding(g, Severity::kWarning, "`i_clmap` is not a PID parameter control_toolbox reads", 8);
  expect_finding(g, Severity::kWarning, "no `d:` for q_B: ROS uses 0", 8);
  EXPECT_TRUE(g.K_D(1, 1) == Interval(0.0));
  // ROS 1 accepts integer literals for doubles: no finding for `p: 100`.
  EXPECT_EQ(count(g, Severity::kWarning, "integer literal"), 0);
  // Without p, control_toolbox does not start the controller.
  expect_refused(write(kArm + kSecondJoint + "  pid: {i: 1, d: 1}\n"), planar(), 8, "no `p:` for q_B");
}

TEST(Ros1Gains, GainsSpellingAndTrajectoryControllerAndNamespaces) {
  Gains g = fbv::load_gains(write(kArm + kSecondJoint + "  gains: {p: 7, i: 1, d: 2, i_clamp: 1}\n"), planar());
  EXPECT_TRUE(encloses(g.K_P(1, 1), "7"));
  expect_refused(write(kArm + kSecondJoint + "  pid: {p: 7}\n  gains: {p: 7}\n"), planar(), 9,
                 "both `pid:` and `gains:`");
  g = fbv::load_gains(write("rover:\n"
                            "  arm_controller:\n"
                            "    type: effort_controllers/JointTrajectoryController\n"
                            "    joints: [q_B, q_A]\n"
                            "    gains:\n"
                            "      q_A: {p: 50, i: 2, d: 5, i_clamp: 1}\n"
                            "      q_B: {p: 60, i: 2, d: 6, i_clamp: 1}\n"),
                      planar());
  EXPECT_EQ(g.format, "ros1");
  EXPECT_TRUE(encloses(g.K_P(0, 0), "50"));
  EXPECT_TRUE(encloses(g.K_D(1, 1), "6"));
  expect_refused(write("arm_controller:\n"
                       "  type: effort_controllers/JointTrajectoryController\n"
                       "  joints: [q_A, q_B]\n"
                       "  gains:\n"
                       "    q_A: {p: 50, i: 2, d: 5, i_clamp: 1}\n"),
                 planar(), 3, "gives no PID gains for q_B");
}

TEST(Ros1Gains, ActiveJointWithoutGainsIsBadInput) {
  expect_refused(write(kArm), planar(), 0, "no gains for active joint q_B");
}

TEST(Ros1Gains, TwoControllersForOneJointAreBadInput) {
  expect_refused(write(kArm + kSecondJoint + "  pid: {p: 1, i: 1, d: 1, i_clamp: 1}\n" +
                       "other_controller:\n"
                       "  type: effort_controllers/JointPositionController\n"
                       "  joint: q_A\n"
                       "  pid: {p: 1, i: 1, d: 1, i_clamp: 1}\n"),
                 planar(), 11, "q_A has gains twice: in `joint1_position_controller` (line 3) and in `other_controller`");
}

TEST(Ros1Gains, ControllersThatAreNotPositionPidsAreRefusedForActiveJoints) {
  expect_refused(write(kArm +
                       "joint2_position_controller:\n"
                       "  type: position_controllers/JointPositionController\n"
                       "  joint: q_B\n"
                       "  pid: {p: 1, i: 1, d: 1}\n"),
                 planar(), 6, "but is a position_controllers/JointPositionController");
  expect_refused(write(kArm + "joint2_position_controller:\n  joint: q_B\n  pid: {p: 1, i: 1, d: 1}\n"), planar(), 5,
                 "has no `type:`");
}

TEST(Ros1Gains, NumbersMustBeNumbersAsRosReadsThem) {
  for (const char* bad : {"\"70\"", "'70'", ".nan", ".inf", "pi", "seventy"}) {
    SCOPED_TRACE(bad);
    expect_refused(write(kArm + kSecondJoint + "  pid:\n    p: " + bad + "\n"), planar(), 9);
  }
  // What PyYAML, ROS 1's loader, reads as a string or as octal.
  for (const char* bad : {"1e2", "1.0e2", "-.5", "010"}) {
    SCOPED_TRACE(bad);
    expect_refused(write(kArm + kSecondJoint + "  pid: {p: 1, i: " + bad + ", d: 1, i_clamp: 1}\n"), planar(), 8,
                   "ROS 1 (PyYAML, YAML 1.1) does not read");
  }
  for (const char* good : {"1.0e+2", "-0.5", ".5", "5.", "0", "+3"}) {
    SCOPED_TRACE(good);
    EXPECT_NO_THROW(second_joint_pid(std::string("{p: 1, i: ") + good + ", d: 1, i_clamp: 1}"));
  }
  expect_refused(write(kArm + kSecondJoint + "  pid: {p: 1, p: 2}\n"), planar(), 8, "appears twice");
  expect_refused(write(kArm + kSecondJoint + "  pid: {p: 1, i: 1, d: 1.0e+308, i_clamp: 1}\n"), planar(), 8,
                 "d = 1.0e+308 is beyond");
}

// ---- ROS 2 -----------------------------------------------------------------------------

TEST(Ros2Gains, ControllerManagerTypeAndEffortInterface) {
  const Gains g = fbv::load_gains(data("rover_ros2.yaml"), rover());
  EXPECT_EQ(g.format, "ros2");
  EXPECT_TRUE(diagonal(g.K_P, "70.369"));
  EXPECT_TRUE(diagonal(g.K_I, "25"));
  EXPECT_TRUE(diagonal(g.K_D, "13"));
  EXPECT_EQ(count(g, Severity::kNote, "is clamped to [-5, 5]: a saturation"), 3) << all_lint(g);
  EXPECT_EQ(g.lint.size(), 3u) << all_lint(g);
}

const std::string kRos2Head =
    "arm_controller:\n"                                      // 1
    "  ros__parameters:\n"                                   // 2
    "    gains:\n"                                           // 3
    "      q_A: {p: 70.0, i: 2.0, d: 5.0, i_clamp: 1.0}\n";  // 4, then q_B on line 5

Gains ros2_second_joint(const std::string& pid) {
  return fbv::load_gains(write(kRos2Head + "      q_B: " + pid + "\n"), planar());
}

TEST(Ros2Gains, IntegerLiteralsAreRefusedByRos2ParameterTyping) {
  const Gains g = ros2_second_joint("{p: 70, i: 2.0, d: 5.0, i_clamp: 1}");
  expect_finding(g, Severity::kWarning, "`p: 70` is an integer literal: ROS 2 declares `p` as a double", 5);
  expect_finding(g, Severity::kWarning, "write `1.0`", 5);
  EXPECT_EQ(count(g, Severity::kWarning, "integer literal"), 2) << all_lint(g);
  EXPECT_TRUE(encloses(g.K_P(1, 1), "70"));  // the gains are used as given
}

TEST(Ros2Gains, TypeUnknownInThisFileIsNoted) {
  const Gains g = ros2_second_joint("{p: 70.0, i: 2.0, d: 5.0, i_clamp: 1.0}");
  expect_finding(g, Severity::kNote, "this file does not say which controller type `arm_controller` is nor what", 1);
  const Gains plain = fbv::load_gains(write("gains:\n"
                                            "  q_A: {p: 70.0, i: 2.0, d: 5.0, i_clamp: 1.0}\n"
                                            "  q_B: {p: 60.0, i: 2.0, d: 5.0, i_clamp: 1.0}\n"),
                                      planar());
  EXPECT_EQ(plain.format, "ros2");
  EXPECT_TRUE(encloses(plain.K_P(1, 1), "60"));
  EXPECT_EQ(count(plain, Severity::kNote, "this file does not say"), 1) << all_lint(plain);
}

TEST(Ros2Gains, IntegralClampDependsOnTheRelease) {
  expect_finding(ros2_second_joint("{p: 70.0, i: 2.0, d: 5.0}"), Severity::kWarning,
                 "no integral clamp is given for q_B: on ROS 2 Humble and Iron", 5);
  const Gains g = ros2_second_joint("{p: 70.0, i: 2.0, d: 5.0, i_clamp_max: .inf, i_clamp_min: -.inf}");
  EXPECT_EQ(count(g, Severity::kWarning, "clamp"), 0) << all_lint(g);
  expect_finding(ros2_second_joint("{p: 70.0, i: 2.0, d: 5.0, i_clamp_max: 0.0}"), Severity::kWarning,
                 "clamped to [-inf, 0]: it can push one way only", 5);
}

TEST(Ros2Gains, OutputClampsAndAntiwindupAreNoted) {
  const Gains g = ros2_second_joint(
      "{p: 70.0, i: 2.0, d: 5.0, i_clamp: 1.0, u_clamp_max: 50.0,\n"
      "            u_clamp_min: -.inf, antiwindup_strategy: back_calculation,\n"
      "            angle_wraparound: false}");
  expect_finding(g, Severity::kNote, "`u_clamp_max: 50.0`: the PID output is clamped", 5);
  expect_finding(g, Severity::kNote, "`antiwindup_strategy: back_calculation`", 6);
  EXPECT_EQ(count(g, Severity::kNote, "which the theorem does not model"), 2) << all_lint(g);
}

TEST(Ros2Gains, ControllersThatDoNotCommandEffortAreRefused) {
  const std::string manager =
      "controller_manager:\n"
      "  ros__parameters:\n"
      "    arm_controller: {type: joint_trajectory_controller/JointTrajectoryController}\n";
  const std::string gains =
      "    gains:\n"
      "      q_A: {p: 70.0, i: 2.0, d: 5.0, i_clamp: 1.0}\n"
      "      q_B: {p: 70.0, i: 2.0, d: 5.0, i_clamp: 1.0}\n";
  const std::string arm = "arm_controller:\n  ros__parameters:\n";
  expect_refused(write(manager + arm + "    command_interfaces: [velocity]\n" + gains), planar(), 6,
                 "but commands `velocity`");
  expect_refused(write("controller_manager:\n  ros__parameters:\n"
                       "    arm_controller: {type: forward_command_controller/ForwardCommandController}\n" +
                       arm + gains),
                 planar(), 3, "but is a forward_command_controller/ForwardCommandController");
  const Gains g = fbv::load_gains(write(manager + arm + "    command_interfaces: [effort]\n" + gains), planar());
  EXPECT_EQ(count(g, Severity::kNote, "this file does not say"), 0) << all_lint(g);
  EXPECT_EQ(count(g, Severity::kWarning, ""), 0) << all_lint(g);
}

TEST(Ros2Gains, ActiveJointWithoutGainsAndDuplicatesAreBadInput) {
  expect_refused(write(kRos2Head), planar(), 0, "no gains for active joint q_B");
  expect_refused(write(kRos2Head + "      q_B: {p: 1.0, i: 1.0, d: 1.0}\n" +
                       "other_controller:\n  ros__parameters:\n    gains:\n      q_A: {p: 1.0, i: 1.0, d: 1.0}\n"),
                 planar(), 9, "q_A has gains twice");
}

TEST(RosGains, MixedOrUnrecognisedFilesAreBadInput) {
  expect_refused(write(kArm + kRos2Head), planar(), 1, "mixes ROS 1 controllers");
  expect_refused(write("publish_rate: 30\nsomething: {else: 1}\n"), planar(), 1, "not a gains file");
}

// Found by fuzzing: the controller search followed every alias of a mapping, ten levels of ten
// aliases each (10^10 visits) never ended.
TEST(RosGains, AliasesThatMultiplyTheMappingsAreBadInput) {
  std::string yaml = "l0: &l0 {x: 1}\n";
  for (int level = 1; level <= 10; ++level) {
    yaml += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " {";
    for (int k = 0; k < 10; ++k) yaml += (k ? ", k" : "k") + std::to_string(k) + ": *l" + std::to_string(level - 1);
    yaml += "}\n";
  }
  expect_refused(write(yaml), planar(), 0, "more than 100000 mappings");
}

// Found by probing: ROS 1's number check was a std::regex, which recursed per character and
// overflowed the stack on a 5 MB decimal.
TEST(Ros1Gains, LongDecimalsAreCheckedWithoutRecursion) {
  const Gains g = second_joint_pid("{p: 1." + std::string(5'000'000, '0') + "1, i: 1, d: 1, i_clamp: 1}");
  EXPECT_TRUE(g.K_P(1, 1).contains(1.0));
}

}  // namespace
