// Bad model input, one test per class: load_robot_model throws InputError on one line that
// names the file (and the line where there is one) and says what is wrong. Each test breaks
// the tiny valid model of test_models.hpp in exactly one place.
#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>

#include "fbv/io/input_error.hpp"
#include "fbv/model/robot_model.hpp"
#include "test_models.hpp"

namespace fbv::test {
namespace {

// The InputError loading `model` throws (a test failure if it throws nothing or another type).
InputError load_error(const std::filesystem::path& model) {
  try {
    load_robot_model(model);
    ADD_FAILURE() << model << " loaded without an error";
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << model << " threw a non-InputError: " << e.what();
  }
  return InputError({}, "(no InputError)");
}

// The message is `file:line[:column]: ...` (just `file: ...` when line is 0), on one line, and
// contains `says`.
void expect_error_at(const InputError& e, const std::filesystem::path& file, int line,
                     std::string_view says) {
  const std::string what = e.what();
  EXPECT_EQ(e.where().file, file.string()) << what;
  EXPECT_EQ(e.where().line, line) << what;
  const std::string prefix = file.string() + (line > 0 ? ":" + std::to_string(line) + ":" : ": ");
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << "expected the prefix '" << prefix << "': " << what;
  EXPECT_NE(what.find(says), std::string::npos) << "expected '" << says << "' in: " << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
}

// The tiny model with one defect in its model file: the error points at `at` in it.
void expect_model_error(std::string_view from, std::string_view to, std::string_view at,
                        std::string_view says) {
  const ScratchDir dir;
  const std::string text = replaced(std::string(kTinyModel), from, to);
  const auto model = write_tiny_model(dir, text);
  expect_error_at(load_error(model), model, at.empty() ? 0 : line_of(text, at), says);
}

// The tiny model with one defect in its URDF: the error points at `at` in the URDF.
void expect_urdf_error(std::string_view from, std::string_view to, std::string_view at,
                       std::string_view says) {
  const ScratchDir dir;
  const std::string text = replaced(std::string(kTinyUrdf), from, to);
  const auto model = write_tiny_model(dir, kTinyModel, text);
  expect_error_at(load_error(model), dir.path() / "robot.urdf", line_of(text, at), says);
}

TEST(ModelErrors, TinyModelIsValid) {
  const ScratchDir dir;
  const RobotModel robot = load_robot_model(write_tiny_model(dir));
  EXPECT_EQ(robot.n_passive, 2);
  EXPECT_EQ(robot.n_active, 1);
}

TEST(ModelErrors, UnreadableFile) {
  const ScratchDir dir;
  expect_error_at(load_error(dir.path() / "missing.yaml"), dir.path() / "missing.yaml", 0, "cannot read");
  // A readable model file naming a URDF that is not there: the URDF is the file to blame.
  const auto model = dir.write("model.yaml", kTinyModel);
  expect_error_at(load_error(model), dir.path() / "robot.urdf", 0, "cannot read");
}

TEST(ModelErrors, MalformedYaml) {
  expect_model_error("active: [shoulder]", "active: [shoulder", "locked:", "malformed YAML");
}

TEST(ModelErrors, MalformedUrdfXml) {
  expect_urdf_error("  </link>\n  <link name=\"arm\">", "  <link name=\"arm\">", "</robot>", "malformed XML");
}

// The suggested command must not write over its own input.
// xacro is recognised by what only xacro reads (a `xacro:` element, `${...}`, `$(...)`), and
// the error is at the first of them with the command that expands the file.
TEST(ModelErrors, XacroFileNamesTheXacroCommand) {
  const std::string property = "<xacro:property name=\"l\" value=\"0.4\"/>\n  <link name=\"base\">";
  expect_urdf_error("<link name=\"base\">", property, "<xacro:property", "`xacro robot.urdf > robot.expanded.urdf`");
  expect_urdf_error("<origin xyz=\"0.4 0 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"${l} 0 0\" rpy=\"0 0 0\"/>",
                    "${l}", "this is a xacro file");
  expect_urdf_error("<mass value=\"0.5\"/>", "<mass value=\"$(arg hand_mass)\"/>", "$(arg", "this is a xacro file");
  const ScratchDir dir;
  const std::string text = replaced(std::string(kTinyUrdf), "<link name=\"base\">", property);
  dir.write("robot.urdf.xacro", text);
  const auto model = dir.write("model.yaml", replaced(std::string(kTinyModel), "urdf: robot.urdf", "urdf: robot.urdf.xacro"));
  expect_error_at(load_error(model), dir.path() / "robot.urdf.xacro", line_of(text, "<xacro:property"),
                  "`xacro robot.urdf.xacro > robot.urdf`");
}

// Expanded URDFs keep the namespace declaration (the Jaco 2 file does): it is no reason to refuse them.
TEST(ModelErrors, XacroNamespaceAloneIsAPlainUrdf) {
  const ScratchDir dir;
  const std::string urdf = replaced(std::string(kTinyUrdf), "<robot name=\"tiny\">",
                                    "<robot name=\"tiny\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">");
  EXPECT_EQ(load_robot_model(write_tiny_model(dir, kTinyModel, urdf)).n_active, 1);
}

TEST(ModelErrors, UnknownActiveJoint) {
  expect_model_error("active: [shoulder]", "active: [sholder]", "active:", "no joint 'sholder'");
}

TEST(ModelErrors, UnknownLockedJoint) {
  expect_model_error("locked: {wrist: 0}", "locked: {wirst: 0}", "locked:", "no joint 'wirst'");
}

TEST(ModelErrors, MovingJointNeitherActiveNorLocked) {
  expect_model_error("locked: {wrist: 0}\n", "", "active:", "'wrist' (line " + std::to_string(line_of(kTinyUrdf, "<joint name=\"wrist\"")) + ")");
}

// Every undeclared joint and every unknown name in one message, with the joint a typo was meant for.
TEST(ModelErrors, AllUndeclaredAndUnknownJointsInOneError) {
  const ScratchDir dir;
  const std::string text = replaced(replaced(std::string(kTinyModel), "locked: {wrist: 0}\n", "locked: {wirst: 0}\n"),
                                    "active: [shoulder]", "active: [sholder]");
  const auto model = write_tiny_model(dir, text);
  const InputError e = load_error(model);
  expect_error_at(e, model, line_of(text, "active:"), "no joint 'sholder' in robot.urdf (did you mean 'shoulder'?)");
  const std::string what = e.what();
  EXPECT_NE(what.find("no joint 'wirst' in robot.urdf (did you mean 'wrist'?)"), std::string::npos) << what;
  EXPECT_NE(what.find("'shoulder' (line " + std::to_string(line_of(kTinyUrdf, "<joint name=\"shoulder\"")) + "), 'wrist' (line"),
            std::string::npos) << what;
}

// A vendor prefixes its joint names: the unprefixed name points at the real one; a name like
// no joint gets no suggestion.
TEST(ModelErrors, DidYouMeanFindsPrefixedNamesOnly) {
  const ScratchDir dir;
  const std::string urdf = replaced(std::string(kTinyUrdf), "<joint name=\"shoulder\"", "<joint name=\"acme_arm_shoulder\"");
  const auto model = write_tiny_model(dir, kTinyModel, urdf);
  expect_error_at(load_error(model), model, line_of(kTinyModel, "active:"), "no joint 'shoulder' in robot.urdf (did you mean 'acme_arm_shoulder'?)");
  const std::string unrelated = replaced(std::string(kTinyModel), "active: [shoulder]", "active: [elbow_lift]");
  const InputError e = load_error(write_tiny_model(dir, unrelated));
  EXPECT_NE(std::string(e.what()).find("no joint 'elbow_lift' in robot.urdf;"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("(its joints: shoulder wrist)"), std::string::npos) << e.what();
  // A letter is the tail of many names, a suggestion of none.
  const InputError letter = load_error(write_tiny_model(dir, replaced(std::string(kTinyModel), "active: [shoulder]", "active: [r]")));
  EXPECT_EQ(std::string(letter.what()).find("did you mean"), std::string::npos) << letter.what();
}

// A locked joint's body is built at its value: outside the URDF limits it is a pose the arm cannot take.
TEST(ModelErrors, LockedValueOutsideTheJointLimits) {
  const std::string swapped = "active: [wrist]\nlocked: {shoulder: 1.6}";
  const std::string base = replaced(replaced(std::string(kTinyModel), "active: [shoulder]\n", ""), "locked: {wrist: 0}", swapped);
  const ScratchDir dir;
  const auto model = write_tiny_model(dir, base);
  expect_error_at(load_error(model), model, line_of(base, "locked:"), "locked value 1.6 of joint 'shoulder' is outside its <limit> [-1.5, 1.5]");
  EXPECT_NO_THROW(load_robot_model(write_tiny_model(dir, replaced(base, "shoulder: 1.6", "shoulder: 1.5"))));
}

// A warning: loaded with the warning at `file:line`, refused with the same message under strict.
void expect_warning(std::string_view model_text, std::string_view urdf_text, const std::string& file_name, int line,
                    std::string_view says) {
  const ScratchDir dir;
  const auto model = write_tiny_model(dir, model_text, urdf_text);
  const RobotModel robot = load_robot_model(model);
  ASSERT_EQ(robot.warnings.size(), 1u);
  const std::string text = robot.warnings[0].text();
  EXPECT_EQ(text.rfind((dir.path() / file_name).string() + ":" + std::to_string(line) + ":", 0), 0u) << text;
  EXPECT_NE(text.find(says), std::string::npos) << text;
  try {
    load_robot_model(model, {.strict = true});
    ADD_FAILURE() << "a strict load accepted: " << text;
  } catch (const InputError& e) {
    expect_error_at(e, dir.path() / file_name, line, says);
    EXPECT_NE(std::string(e.what()).find("--strict"), std::string::npos) << e.what();
  }
}

TEST(ModelWarnings, TinyModelHasNone) {
  const ScratchDir dir;
  EXPECT_TRUE(load_robot_model(write_tiny_model(dir)).warnings.empty());
}

TEST(ModelWarnings, MovingLinksWithoutInertial) {
  const std::string hand_inertial = R"(    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
)";
  const std::string urdf = replaced(std::string(kTinyUrdf), hand_inertial, "");
  expect_warning(kTinyModel, urdf, "robot.urdf", line_of(urdf, "<link name=\"hand\">"),
                 "moving links without <inertial>: 'hand' (line " + std::to_string(line_of(urdf, "<link name=\"hand\">")) + ")");
}

TEST(ModelWarnings, StiffnessOrDampingNotPositiveDefiniteAtRest) {
  const std::string stiff = replaced(std::string(kTinyModel), "[\"2*k\", \"0\"]", "[\"-2*k\", \"0\"]");
  expect_warning(stiff, kTinyUrdf, "model.yaml", line_of(stiff, "-2*k"), "K_s is not positive definite at the rest point");
  const std::string damp = replaced(std::string(kTinyModel), "[\"10\", \"0\"]", "[\"0\", \"0\"]");
  expect_warning(damp, kTinyUrdf, "model.yaml", line_of(damp, "damping:") + 1, "B_s is not positive definite at the rest point");
}

TEST(ModelErrors, BaseAndMountErrors) {
  const std::string base = "base: {mass: 60, com: [0, 0, 0.1], inertia: {ixx: 2, iyy: 3, izz: 4}}\n";
  // Without passive joints the base would be the fixed world (refused before `preload:` and
  // `suspension:`, which need them too).
  const std::string passive = "passive:\n  - {name: z, type: prismatic, axis: [0, 0, 1], range: [-0.1, 0.1]}\n"
                              "  - {name: pitch, type: revolute, axis: [0, 1, 0], range: [-0.5, 0.5]}\n";
  expect_model_error(passive, base, "base:", "`base:` needs passive coordinates");
  expect_model_error("parameters:", "base: {mass: -1, com: [0, 0, 0], inertia: {ixx: 1, iyy: 1, izz: 1}}\nparameters:",
                     "base:", "negative mass");
  expect_model_error("parameters:", "base: {mass: 1, com: [0, 0, 0], inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 5}}\nparameters:",
                     "base:", "not positive semi-definite");
  expect_model_error("parameters:", "mount: {xyz: [0, 0, 0.2], rpy: [0, 0]}\nparameters:", "mount:", "three");
  expect_model_error("parameters:", "mount: {xyz: [0, 0, 0.2], ypr: [0, 0, 0]}\nparameters:", "mount:", "unknown key `ypr`");
}

TEST(ModelErrors, UnknownTopLevelKey) {
  expect_model_error("parameters:", "parameter:", "parameter:", "unknown key `parameter`");
}

TEST(ModelErrors, FloatingJoint) {
  expect_urdf_error("<joint name=\"wrist\" type=\"continuous\">", "<joint name=\"wrist\" type=\"floating\">",
                    "<joint name=\"wrist\"", "floating");
}

TEST(ModelErrors, PlanarJoint) {
  expect_urdf_error("<joint name=\"wrist\" type=\"continuous\">", "<joint name=\"wrist\" type=\"planar\">",
                    "<joint name=\"wrist\"", "planar");
}

TEST(ModelErrors, MimicJoint) {
  expect_urdf_error("<axis xyz=\"1 0 0\"/>", "<axis xyz=\"1 0 0\"/>\n    <mimic joint=\"shoulder\"/>",
                    "<joint name=\"wrist\"", "mimic");
}

TEST(ModelErrors, NegativeMass) {
  expect_urdf_error("<mass value=\"1.0\"/>", "<mass value=\"-1.0\"/>", "<mass value=\"-1.0\"/>", "negative mass");
}

TEST(ModelErrors, NonPsdInertia) {
  expect_urdf_error("ixx=\"0.011\" ixy=\"0\"", "ixx=\"0.011\" ixy=\"0.5\"", "ixx=\"0.011\"",
                    "not positive semi-definite");
}

TEST(ModelErrors, NonFiniteNumbers) {
  const std::pair<const char*, const char*> cases[] = {{"nan", "finite"}, {"inf", "finite"}, {"1e999", "too large"}};
  for (const auto& [bad, says] : cases) {
    SCOPED_TRACE(bad);
    const std::string mass = std::string("<mass value=\"") + bad + "\"/>";
    expect_urdf_error("<mass value=\"1.0\"/>", mass, mass, says);
    const std::string origin = std::string("<origin xyz=\"0.4 0 ") + bad + "\"";  // urdfdom's message has no line
    expect_urdf_error("<origin xyz=\"0.4 0 0\"", origin, origin, says);
    const std::string gravity = std::string("gravity: [0, 0, ") + bad + "]";
    expect_model_error("gravity: [0, 0, -9.81]", gravity, gravity, says);
  }
}

// The joints must make the links one tree (issue 19 #1: a joint from a link to itself left a
// declared coordinate unattached, and eval corrupted the heap).
TEST(ModelErrors, JointsThatDoNotMakeOneTree) {
  const std::string wrist_parent = "<parent link=\"arm\"/>\n    <child link=\"hand\"/>";
  expect_urdf_error(wrist_parent, "<parent link=\"hand\"/>\n    <child link=\"hand\"/>", "<joint name=\"wrist\"",
                    "the parent and the child are both link 'hand'");
  expect_urdf_error(wrist_parent, "<parent link=\"arm\"/>\n    <child link=\"palm\"/>", "<child link=\"palm\"",
                    "the child link 'palm' is not declared");
  expect_urdf_error(wrist_parent, "<child link=\"hand\"/>", "<joint name=\"wrist\"", "no <parent link=");
  expect_urdf_error(wrist_parent, "<parent link=\"base\"/>\n    <child link=\"arm\"/>", "<joint name=\"wrist\"",
                    "link 'arm' is already the child of joint 'shoulder'");
  const std::string cycle = "  <link name=\"x\"/>\n  <link name=\"y\"/>\n"
                            "  <joint name=\"xy\" type=\"fixed\"><parent link=\"x\"/><child link=\"y\"/></joint>\n"
                            "  <joint name=\"yx\" type=\"fixed\"><parent link=\"y\"/><child link=\"x\"/></joint>\n</robot>";
  expect_urdf_error("</robot>", cycle, "<joint name=\"xy\"", "joints xy, yx form a cycle not connected to the root link 'base'");
  expect_urdf_error("</robot>", "  <link name=\"orphan\"/>\n</robot>", "<link name=\"orphan\"",
                    "this link and link 'base'");
  expect_urdf_error("<link name=\"hand\">", "<link name=\"arm\">", "<link name=\"arm\">\n    <inertial>\n      <origin xyz=\"0.05",
                    "a second link named 'arm'");
}

// Issue 19 #2: TinyXML recursed once per nesting level (SIGSEGV after 16 s at 100,000 levels).
TEST(ModelErrors, XmlNestedOrWideBeyondAUrdf) {
  std::string deep;
  for (int k = 0; k < 100000; ++k) deep += "<a>";
  expect_urdf_error("</robot>", deep + "\n</robot>", "<a><a>", "nested more than 100 deep");
  std::string wide = "<a";
  for (int k = 0; k < 101; ++k) wide += " x" + std::to_string(k) + "=\"0\"";
  expect_urdf_error("</robot>", wide + "/>\n</robot>", "<a x0", "more than 100 attributes");
  // Nesting is counted as TinyXML reads it: a quoted "/>" ends no element, "/>" ends an empty
  // one, end tags close, comments and CDATA hold no elements.
  std::string quoted;
  for (int k = 0; k < 101; ++k) quoted += "<a x=\"/>\">";
  expect_urdf_error("</robot>", quoted + "\n</robot>", "<a x=", "nested more than 100 deep");
  std::string flat = "<a>";
  for (int k = 0; k < 150; ++k) flat += "<b/><c x='>'></c><!-- <d> --><![CDATA[<e>]]>";
  const ScratchDir dir;
  EXPECT_NO_THROW(load_robot_model(
      write_tiny_model(dir, kTinyModel, replaced(std::string(kTinyUrdf), "</robot>", flat + "</a>\n</robot>"))));
  // A declaration whose quotes TinyXML could pair past its first '>' is refused, not guessed.
  expect_urdf_error("<?xml version=\"1.0\"?>", "<?xml version=\">\"?>", "<?xml", "malformed XML declaration");
}

// TinyXML steps over a UTF-8 character by the length its first byte announces: a cut-short one
// swallowed a following "</" (nesting that the shape scan saw closed: this pattern overflowed the
// stack) or the NUL that ends the text (a read past the buffer, found by fuzz_urdf).
TEST(ModelErrors, TextThatIsNotUtf8) {
  std::string swallowed = "<a>";
  for (int k = 0; k < 60000; ++k) swallowed += "\xe8</a><a>";
  expect_urdf_error("</robot>", swallowed + "</a>\n</robot>", "\xe8", "byte 0xE8 does not start a valid UTF-8 character");
  expect_urdf_error("</robot>", "</robot>\n\xe8", "\xe8", "byte 0xE8 does not start a valid UTF-8 character");
  for (const char* invalid : {"\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xf5\x80\x80\x80", "\xbf"})
    expect_urdf_error("</robot>", std::string("<!-- ") + invalid + " -->\n</robot>", invalid, "does not start a valid UTF-8");
  expect_urdf_error("</robot>", std::string("<!-- ") + '\0' + " -->\n</robot>", "<!--", "a NUL byte");
  // Every valid length loads: 2 (e-acute), 3 (euro sign), 4 (U+1F916), and the byte-order mark.
  const ScratchDir dir;
  const std::string text = "\xef\xbb\xbf" + replaced(std::string(kTinyUrdf), "</robot>", "<!-- \xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96 -->\n</robot>");
  EXPECT_NO_THROW(load_robot_model(write_tiny_model(dir, kTinyModel, text)));
}

// Issue 19 #3: the loader recursed once per link (a 60,000-link chain overflowed the stack).
TEST(ModelErrors, LongChainsOfFixedJoints) {
  const auto chain = [](int links, bool masses) {
    const std::string inertial =
        masses ? "<inertial><mass value=\"0.001\"/><inertia ixx=\"1e-6\" iyy=\"1e-6\" izz=\"1e-6\"/></inertial>" : "";
    std::string text;
    for (int k = 0; k < links; ++k)
      text += "  <link name=\"c" + std::to_string(k) + "\">" + inertial + "</link>\n"
              "  <joint name=\"f" + std::to_string(k) + "\" type=\"fixed\"><parent link=\"" +
              (k == 0 ? std::string("hand") : "c" + std::to_string(k - 1)) + "\"/><child link=\"c" + std::to_string(k) +
              "\"/><origin xyz=\"0.001 0 0\"/></joint>\n";
    return replaced(std::string(kTinyUrdf), "</robot>", text + "</robot>");
  };
  {
    const ScratchDir dir;
    const std::string text = chain(60000, false);
    const auto model = write_tiny_model(dir, kTinyModel, text);
    expect_error_at(load_error(model), dir.path() / "robot.urdf", line_of(text, "<link name=\"c9997\""),
                    "more than 10000 links");
  }
  // 9,997 links below the tiny model's three: the whole chain rides on the wrist's body.
  const ScratchDir dir;
  const RobotModel robot = load_robot_model(write_tiny_model(dir, kTinyModel, chain(9997, true)));
  EXPECT_EQ(robot.link_masses.size(), 10000u);
  EXPECT_NEAR(robot.total_mass.midpoint(), 3.5 + 9.997, 1e-9);
}

TEST(ModelErrors, MoreCoordinatesThanTheCap) {
  std::string joints, active;
  for (int k = 0; k < 62; ++k) {  // with z, pitch and shoulder: 65 coordinates
    const std::string c = "c" + std::to_string(k);
    joints += "  <link name=\"" + c + "\"/>\n  <joint name=\"" + c + "\" type=\"continuous\"><parent link=\"" +
              (k == 0 ? std::string("hand") : "c" + std::to_string(k - 1)) + "\"/><child link=\"" + c + "\"/></joint>\n";
    active += ", " + c;
  }
  const ScratchDir dir;
  const std::string model = replaced(std::string(kTinyModel), "active: [shoulder]", "active: [shoulder" + active + "]");
  const auto file = write_tiny_model(dir, model, replaced(std::string(kTinyUrdf), "</robot>", joints + "</robot>"));
  expect_error_at(load_error(file), file, line_of(model, "active:"), "more than 64 coordinates");
}

// Issue 19 #4: a key that is itself a mapping was a yaml-cpp "bad conversion" (exit 4).
TEST(ModelErrors, KeysThatAreNotNames) {
  const ScratchDir dir;
  const std::string text = std::string(kTinyModel) + "? {a: 1}\n: 2\n";
  expect_error_at(load_error(write_tiny_model(dir, text)), dir.path() / "model.yaml", line_of(text, "? {a"),
                  "a key must be a plain name");
  expect_model_error("parameters:\n  k: 100", "parameters:\n  ? [k]\n  : 100", "? [k]", "a key must be a plain name");
}

TEST(ModelErrors, WrongSuspensionMatrixSize) {
  expect_model_error("- [\"10\", \"0\"]", "- [\"10\", \"0\", \"0\"]", "[\"10\"", "3 entries, expected 2");
}

// The line is the entry's; the column is the unknown name's within the expression, as
// docs/model-format.md says (the expression parser's convention).
TEST(ModelErrors, UnknownSymbolInSuspensionExpressionHasTheColumn) {
  const ScratchDir dir;
  const std::string text = replaced(std::string(kTinyModel), "k*(1 + pitch^2)", "k*(1 + pich^2)");
  const auto model = write_tiny_model(dir, text);
  const InputError e = load_error(model);
  expect_error_at(e, model, line_of(text, "pich"), "unknown name 'pich' at column 8");
  EXPECT_EQ(e.where().column, 8) << e.what();
  EXPECT_EQ(e.where().context, "stiffness[1][1]") << e.what();
}

// Interval sqrt, log and division enclose only the defined part of their argument: an entry
// that leaves its domain over the passive domain would give bounds that look certified (issue
// repro: K22 ~ 2 - sqrt(q_R) on q_R in [-1.4, 1.4]). Refused at load, at the offending column.
TEST(ModelErrors, SuspensionEntryOutsideItsDomainIsRefusedAtItsColumn) {
  const std::pair<std::string_view, std::string_view> cases[] = {
      {"k*(2 - sqrt(pitch))", "sqrt of an argument that may be negative (for sure where pitch in"},
      {"k*(1 + log(pitch + 0.5))", "log (or a non-integer power"},
      {"k*(1 + pitch**0.5)", "log (or a non-integer power"},
      {"k*(1 + 1/pitch)", "a division by a value that may be 0"},
      {"k*(1 + pitch**-2)", "a negative power of a value that may be 0"},
      {"k*(1 + tan(4*pitch))", "tan of an argument that may reach a pole"},
      {"k*(1 + 1/(pitch - pitch))", "a division by a value that may be 0"},
  };
  for (const auto& [entry, says] : cases) {
    SCOPED_TRACE(entry);
    expect_model_error("k*(1 + pitch^2)", entry, entry, says);
  }
  // The column is the operation's own, within the entry.
  const ScratchDir dir;
  const auto model = write_tiny_model(dir, replaced(std::string(kTinyModel), "k*(1 + pitch^2)", "k*(1 + 2/pitch)"));
  EXPECT_EQ(load_error(model).where().column, 9);
}

// Proven inside by bisection where the whole-domain enclosure is not enough, and defined
// entries with partial functions load.
TEST(ModelErrors, SuspensionEntriesProvenInsideTheirDomainLoad) {
  for (const char* entry : {"k*(1 + sqrt(pitch^2))", "k*(1 + log(2 + cos(pitch)))", "k/(2 + sin(pitch) - 0.9*sin(pitch))",
                            "k*(1 + (pitch + 1)**0.5)", "k*(1 + tan(pitch))"}) {
    SCOPED_TRACE(entry);
    const ScratchDir dir;
    EXPECT_NO_THROW(load_robot_model(write_tiny_model(dir, replaced(std::string(kTinyModel), "k*(1 + pitch^2)", entry))));
  }
}

TEST(ModelErrors, SuspensionFileCoordinateNotMapped) {
  const ScratchDir dir;
  dir.write("suspension.yaml", R"yaml(coordinates: [height, pitch]
stiffness: [["100", "0"], ["0", "100"]]
damping: [["10", "0"], ["0", "10"]]
)yaml");
  const std::string text = replaced(std::string(kTinyModel), kTinyModel.substr(kTinyModel.find("suspension:")),
                                    "suspension:\n  file: suspension.yaml\n");
  const auto model = write_tiny_model(dir, text);
  // The fix (a `coordinates:` map) goes into the model file's suspension block.
  expect_error_at(load_error(model), model, line_of(text, "file: suspension.yaml"), "'height'");
}

TEST(ModelErrors, MissingPreloadWithPassiveJoints) {
  expect_model_error("preload: {cancel_weight: [z]}\n", "", "", "missing `preload:`");
}

TEST(ModelErrors, PreloadOnCoordinateAfterRevolutePassiveJoint) {
  const std::string z = "  - {name: z, type: prismatic, axis: [0, 0, 1], range: [-0.1, 0.1]}\n";
  const std::string pitch = "  - {name: pitch, type: revolute, axis: [0, 1, 0], range: [-0.5, 0.5]}\n";
  expect_model_error(z + pitch, pitch + z, "cancel_weight", "after the revolute passive joint 'pitch'");
  expect_model_error("cancel_weight: [z]", "cancel_weight: [pitch]", "cancel_weight", "'pitch' is a revolute passive joint");
}

TEST(ModelErrors, PassiveRangeLoAboveHi) {
  expect_model_error("range: [-0.1, 0.1]", "range: [0.1, -0.1]", "range: [0.1", "lo > hi");
}

}  // namespace
}  // namespace fbv::test
