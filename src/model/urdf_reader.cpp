#include "fbv/model/urdf_reader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <fstream>
#include <sstream>

#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"

namespace fbv {
namespace {

// urdfdom reports problems through console_bridge; collect them so the user sees them in the
// error message instead of on stderr in between.
class CollectingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

class ScopedOutput {
 public:
  explicit ScopedOutput(console_bridge::OutputHandler* h) { console_bridge::useOutputHandler(h); }
  ~ScopedOutput() { console_bridge::restorePreviousOutputHandler(); }
};

struct XmlContext {
  std::string file;
  SourceLocation at(const TiXmlNode* node, std::string context = {}) const {
    return {file, node ? node->Row() : 0, node ? node->Column() : 0, std::move(context)};
  }
};

Interval decimal_attribute(const XmlContext& ctx, const TiXmlElement* e, const char* name,
                           const char* fallback) {
  const char* text = e->Attribute(name);
  const std::string value = text ? text : fallback;
  try {
    return Interval::from_decimal(value);
  } catch (const std::invalid_argument& err) {
    throw InputError(ctx.at(e, std::string("<") + e->Value() + " " + name + ">"),
                     std::string(err.what()) + ": write a finite decimal number");
  }
}

Vector3<Interval> decimal_triple(const XmlContext& ctx, const TiXmlElement* e, const char* name,
                                 const char* fallback) {
  const char* text = e ? e->Attribute(name) : nullptr;
  std::istringstream words(text ? text : fallback);
  Vector3<Interval> v;
  std::string word;
  int n = 0;
  for (; words >> word; ++n) {
    if (n == 3) break;
    try {
      v[n] = Interval::from_decimal(word);
    } catch (const std::invalid_argument& err) {
      throw InputError(ctx.at(e, std::string("<") + e->Value() + " " + name + ">"),
                       std::string(err.what()) + ": write three finite decimal numbers");
    }
  }
  if (n != 3)
    throw InputError(ctx.at(e, std::string("<") + e->Value() + " " + name + ">"),
                     "expected three numbers, got '" + std::string(text ? text : "") + "'");
  return v;
}

Placement<Interval> origin_of(const XmlContext& ctx, const TiXmlElement* parent) {
  const TiXmlElement* o = parent->FirstChildElement("origin");
  Placement<Interval> p;
  if (!o) return p;
  p.translation = decimal_triple(ctx, o, "xyz", "0 0 0");
  const Vector3<Interval> rpy = decimal_triple(ctx, o, "rpy", "0 0 0");
  p.rotation = rotation_from_rpy(rpy[0], rpy[1], rpy[2]);
  return p;
}

bool is_xacro(const TiXmlElement* root) {
  for (const TiXmlAttribute* a = root->FirstAttribute(); a; a = a->Next())
    if (std::string(a->Name()).rfind("xmlns:xacro", 0) == 0) return true;
  std::vector<const TiXmlElement*> stack{root};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    if (std::string(e->Value()).rfind("xacro:", 0) == 0) return true;
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
  }
  return false;
}

// Where the xacro expansion of `file` should go: robot.urdf.xacro -> robot.urdf, but never the
// input itself (`xacro robot.urdf > robot.urdf` would truncate it before xacro reads it).
std::string expanded_urdf_name(const std::filesystem::path& file) {
  std::filesystem::path out = file.filename();
  if (out.extension() == ".xacro") out = out.stem();
  if (out.extension() != ".urdf") out.replace_extension(".urdf");
  if (out == file.filename()) out = out.stem().string() + ".expanded.urdf";
  return out.string();
}

Inertia<Interval> inertia_of(const XmlContext& ctx, const TiXmlElement* link, const std::string& name) {
  const TiXmlElement* inertial = link->FirstChildElement("inertial");
  if (!inertial) return {};
  const TiXmlElement* mass = inertial->FirstChildElement("mass");
  const TiXmlElement* tensor = inertial->FirstChildElement("inertia");
  if (!mass || !tensor)
    throw InputError(ctx.at(inertial, "link " + name),
                     "<inertial> needs both <mass value=...> and <inertia ixx=... izz=...>");
  const Interval m = decimal_attribute(ctx, mass, "value", "");
  if (certainly_lt(m, Interval(0.0)))
    throw InputError(ctx.at(mass, "link " + name), "negative mass: masses must be >= 0");
  Matrix3<Interval> i_local;
  const Interval ixx = decimal_attribute(ctx, tensor, "ixx", "0"), iyy = decimal_attribute(ctx, tensor, "iyy", "0"),
                 izz = decimal_attribute(ctx, tensor, "izz", "0"), ixy = decimal_attribute(ctx, tensor, "ixy", "0"),
                 ixz = decimal_attribute(ctx, tensor, "ixz", "0"), iyz = decimal_attribute(ctx, tensor, "iyz", "0");
  i_local << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  if (const auto smallest = negative_principal_moment(i_local))
    throw InputError(ctx.at(tensor, "link " + name),
                     "inertia tensor is not positive semi-definite (smallest eigenvalue " +
                         std::to_string(*smallest) + "): check the signs of ixy, ixz, iyz");
  const Placement<Interval> o = origin_of(ctx, inertial);
  return inertia_from_com(m, o.translation, Matrix3<Interval>(o.rotation * i_local * o.rotation.transpose()));
}

std::string read_text(const std::filesystem::path& file) {
  return read_input_file(file, kMaxModelFileBytes, "URDF file (relative paths are relative to the model file)");
}

}  // namespace

std::optional<double> negative_principal_moment(const Matrix3<Interval>& tensor) {
  // A physical inertia tensor is positive semi-definite (and satisfies the triangle inequality,
  // which PSD with these principal moments implies for point masses only; PSD is what the
  // dynamics needs for a positive-definite H).
  Eigen::Matrix3d mid;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mid(r, c) = tensor(r, c).midpoint();
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(mid).eigenvalues()[0];
  if (smallest < -1e-12 * std::max(1.0, mid.cwiseAbs().maxCoeff())) return smallest;
  return std::nullopt;
}

Matrix3<Interval> rotation_from_rpy(const Interval& roll, const Interval& pitch, const Interval& yaw) {
  const SinCos r = sincos(roll), p = sincos(pitch), y = sincos(yaw);
  Matrix3<Interval> rx, ry, rz;
  rx << Interval(1.0), Interval(0.0), Interval(0.0), Interval(0.0), r.cos, -r.sin, Interval(0.0), r.sin, r.cos;
  ry << p.cos, Interval(0.0), p.sin, Interval(0.0), Interval(1.0), Interval(0.0), -p.sin, Interval(0.0), p.cos;
  rz << y.cos, -y.sin, Interval(0.0), y.sin, y.cos, Interval(0.0), Interval(0.0), Interval(0.0), Interval(1.0);
  return rz * ry * rx;
}

Matrix3<Interval> rotation_about_axis(const Vector3<Interval>& a, const Interval& angle) {
  const SinCos sc = sincos(angle);
  Matrix3<Interval> k;
  k << Interval(0.0), -a[2], a[1], a[2], Interval(0.0), -a[0], -a[1], a[0], Interval(0.0);
  return Matrix3<Interval>::Identity() + k * sc.sin + (k * k) * (Interval(1.0) - sc.cos);
}

const UrdfJoint* UrdfRobot::joint(const std::string& name) const {
  for (const auto& j : joints)
    if (j.name == name) return &j;
  return nullptr;
}

std::vector<const UrdfJoint*> UrdfRobot::children_of(const std::string& link) const {
  std::vector<const UrdfJoint*> r;
  for (const auto& j : joints)
    if (j.parent == link) r.push_back(&j);
  return r;
}

UrdfRobot read_urdf(const std::filesystem::path& file) {
  RoundingScope rounding;
  const XmlContext ctx{file.string()};
  const std::string text = read_text(file);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError({file.string(), doc.ErrorRow(), doc.ErrorCol()},
                     std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (!root) throw InputError({file.string()}, "empty XML document: expected <robot>");
  if (is_xacro(root)) {
    const std::string name = file.filename().string(), expanded = expanded_urdf_name(file);
    throw InputError(ctx.at(root), "this is a xacro file, not a URDF: expand it first with `xacro " + name + " > " +
                                       expanded + "` (ROS: `ros2 run xacro xacro " + name + " -o " + expanded +
                                       "`) and point the model file at the result");
  }
  if (std::string(root->Value()) != "robot")
    throw InputError(ctx.at(root), "root element is <" + std::string(root->Value()) + ">, expected <robot>");

  // Every number that enters a bound is re-read from the XML, and read before urdfdom parses the
  // file: a bad one (nan, 1e999, a typo) is then reported at its line, where urdfdom would only
  // say which element it could not parse.
  UrdfRobot robot;
  robot.file = file;
  for (const TiXmlElement* e = root->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    UrdfLink link;
    link.name = e->Attribute("name") ? e->Attribute("name") : "";
    link.line = e->Row();
    link.inertia = inertia_of(ctx, e, link.name);
    robot.links[link.name] = link;
  }
  std::vector<const TiXmlElement*> joint_elements;
  for (const TiXmlElement* e = root->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    UrdfJoint j;
    j.name = e->Attribute("name") ? e->Attribute("name") : "";
    j.line = e->Row();
    const std::string type = e->Attribute("type") ? e->Attribute("type") : "";
    j.origin = origin_of(ctx, e);
    if (type == "revolute" || type == "continuous" || type == "prismatic") {
      const Vector3<Interval> a = decimal_triple(ctx, e->FirstChildElement("axis"), "xyz", "1 0 0");
      const Interval norm = sqrt(sqr(a[0]) + sqr(a[1]) + sqr(a[2]));
      if (!certainly_gt(norm, Interval(0.0)))
        throw InputError(ctx.at(e, "joint " + j.name), "joint axis is zero: give a non-zero <axis xyz=...>");
      j.axis = a / norm;
    }
    if (type == "revolute" || type == "prismatic") {
      const TiXmlElement* limit = e->FirstChildElement("limit");
      if (limit && limit->Attribute("lower") && limit->Attribute("upper")) {
        j.lower = decimal_attribute(ctx, limit, "lower", "0");
        j.upper = decimal_attribute(ctx, limit, "upper", "0");
        if (certainly_gt(*j.lower, *j.upper))
          throw InputError(ctx.at(limit, "joint " + j.name), "<limit> lower is above upper");
      }
    }
    robot.joints.push_back(std::move(j));
    joint_elements.push_back(e);
  }

  // Structure and joint kinds as urdfdom understands them.
  CollectingOutput output;
  urdf::ModelInterfaceSharedPtr parsed;
  {
    ScopedOutput scoped(&output);
    parsed = urdf::parseURDF(text);
  }
  if (!parsed)
    throw InputError({file.string()}, "urdfdom rejected the URDF: " +
                                          (output.errors.empty() ? std::string("no details") : output.errors));
  robot.name = parsed->getName();
  robot.root_link = parsed->getRoot()->name;
  for (std::size_t k = 0; k < robot.joints.size(); ++k) {
    UrdfJoint& j = robot.joints[k];
    const TiXmlElement* e = joint_elements[k];
    const auto it = parsed->joints_.find(j.name);
    if (it == parsed->joints_.end()) throw InputError(ctx.at(e, "joint " + j.name), "urdfdom did not load this joint");
    const urdf::Joint& uj = *it->second;
    if (uj.mimic)
      throw InputError(ctx.at(e, "joint " + j.name),
                       "mimic joints are not supported: the theorem needs independent coordinates; "
                       "lock the joint (model file `locked:`) or remove the <mimic> element");
    switch (uj.type) {
      case urdf::Joint::REVOLUTE: j.kind = UrdfJoint::Kind::kRevolute; break;
      case urdf::Joint::CONTINUOUS: j.kind = UrdfJoint::Kind::kContinuous; break;
      case urdf::Joint::PRISMATIC: j.kind = UrdfJoint::Kind::kPrismatic; break;
      case urdf::Joint::FIXED: j.kind = UrdfJoint::Kind::kFixed; break;
      default:
        throw InputError(ctx.at(e, "joint " + j.name),
                         "floating and planar joints are not supported: declare the base motion as "
                         "`passive:` joints in the model file and make the URDF root the chassis link");
    }
    j.parent = uj.parent_link_name;
    j.child = uj.child_link_name;
  }
  return robot;
}

}  // namespace fbv
