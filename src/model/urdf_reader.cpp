#include "fbv/model/urdf_reader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>
#include <sstream>
#include <string_view>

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

// TinyXML 2.6.2, which parses the file twice (here, then inside urdfdom), recurses once per
// nesting level when it parses and again when it frees the tree (about 220 bytes of stack a
// level: 40,000 nested elements overflow an 8 MiB stack), and each element's Parse walks up to
// the document (TiXmlNode::GetDocument), so the time grows with the square of the depth; an
// element's attributes are checked for duplicates one against all. A URDF nests a handful of
// levels and an element has a few attributes, so the text is scanned for both before TinyXML
// sees it. The scan must never see less nesting than TinyXML will: where its reading could
// differ from TinyXML's (an XML declaration whose quotes TinyXML might pair differently), the
// file is refused rather than trusted.
constexpr int kMaxXmlDepth = 100;
constexpr int kMaxXmlAttributes = 100;
// urdfdom recurses once per link of a chain (it overflows at ~200,000) and fbverify's loader
// walks the tree: a cap far above any real robot (the rover's URDF has 5 links) keeps both cheap.
constexpr std::size_t kMaxUrdfLinks = 10000;

int line_at(std::string_view text, std::size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// TinyXML's IsAlpha for UTF-8 input: an element starts with '<' and one of these.
bool starts_element_name(unsigned char c) { return std::isalpha(c) || c == '_' || c >= 127; }

bool is_xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// TinyXML reads `<?xml ... >` (any case, any position) as a declaration and opens a quoted value
// only after `=`; the scan ends it at its first '>'. Both agree when the last quote of each kind
// before that '>' does not follow an `=`: then every value TinyXML opens closes before it.
bool declaration_reads_alike(std::string_view decl) {
  for (const char quote : {'"', '\''}) {
    const std::size_t last = decl.find_last_of(quote);
    if (last == std::string_view::npos) continue;
    std::size_t k = last;
    while (k > 0 && is_xml_space(decl[k - 1])) --k;
    if (k > 0 && decl[k - 1] == '=') return false;
  }
  return true;
}

// TinyXML reads a file that has an XML declaration or a byte-order mark as UTF-8, and steps over
// each character by the length its first byte announces, without looking at the bytes it steps
// over. A sequence cut short therefore takes the NUL at the end of the text (TinyXML then reads
// past the buffer) or a following '<' with it: "<a>\xe8</a><a>" nests the second <a> inside the
// first, so the shape scan, which saw it closed, would let unbounded nesting through. Valid
// UTF-8 (RFC 3629: shortest forms, no surrogates, at most U+10FFFF) without NUL bytes keeps both
// readings in step. XML's default encoding is UTF-8, and an ASCII file is UTF-8.
void check_utf8_text(std::string_view text, const std::string& file) {
  const auto byte = [&](std::size_t at) { return static_cast<unsigned char>(text[at]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char lead = byte(i);
    if (lead == 0)
      throw InputError({file, line_at(text, i)}, "a NUL byte: a URDF is a text file; this one is binary or corrupted");
    const std::size_t length = lead < 0x80 ? 1 : lead >= 0xC2 && lead <= 0xDF ? 2 : lead >= 0xE0 && lead <= 0xEF ? 3
                               : lead >= 0xF0 && lead <= 0xF4                  ? 4
                                                                               : 0;
    // The second byte's range excludes overlong forms (E0, F0), surrogates (ED) and code points
    // above U+10FFFF (F4); the others are continuation bytes 80-BF.
    const unsigned char low = lead == 0xE0 ? 0xA0 : lead == 0xF0 ? 0x90 : 0x80;
    const unsigned char high = lead == 0xED ? 0x9F : lead == 0xF4 ? 0x8F : 0xBF;
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k)
      valid = byte(i + k) >= (k == 1 ? low : 0x80) && byte(i + k) <= (k == 1 ? high : 0xBF);
    if (!valid) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", lead);
      throw InputError({file, line_at(text, i)}, std::string("byte ") + hex +
                                                     " does not start a valid UTF-8 character: save the URDF as UTF-8 "
                                                     "(XML's default encoding; an ASCII file is UTF-8)");
    }
    i += length;
  }
}

void check_xml_shape(std::string_view text, const std::string& file) {
  const auto fail = [&](std::size_t at, const std::string& message) {
    return InputError({file, line_at(text, at)}, message);
  };
  int depth = 0;
  std::size_t i = 0;
  const auto skip_past = [&](std::string_view end) {
    const std::size_t at = text.find(end, i);
    i = at == std::string_view::npos ? text.size() : at + end.size();
  };
  while ((i = text.find('<', i)) != std::string_view::npos) {
    const std::size_t start = i;
    const std::string_view rest = text.substr(i);
    const auto starts_with_nocase = [&](std::string_view prefix) {
      return rest.size() >= prefix.size() &&
             std::equal(prefix.begin(), prefix.end(), rest.begin(),
                        [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); });
    };
    if (rest.starts_with("<!--")) {
      skip_past("-->");
    } else if (rest.starts_with("<![CDATA[")) {
      skip_past("]]>");
    } else if (rest.starts_with("</")) {
      // At the top level TinyXML ignores an end tag: the scan never goes below zero.
      depth = std::max(depth - 1, 0);
      skip_past(">");
    } else if (rest.size() < 2 || !starts_element_name(static_cast<unsigned char>(rest[1]))) {
      skip_past(">");  // <!DOCTYPE ...>, <?...?> and anything TinyXML keeps as "unknown"
      if (starts_with_nocase("<?xml") && !declaration_reads_alike(text.substr(start, i - start)))
        throw fail(start, "malformed XML declaration `<?xml ...?>`: quote its values as version=\"1.0\"");
    } else {
      // A start tag: its attribute values may hold '>' (quoted); it is empty when "/>" ends it.
      int attributes = 0;
      char previous = 0;
      for (++i; i < text.size() && text[i] != '>'; previous = text[i++]) {
        if (text[i] == '"' || text[i] == '\'') {
          const std::size_t close = text.find(text[i], i + 1);
          if (close == std::string_view::npos) return;  // TinyXML stops at the unclosed value
          i = close;
        } else if (text[i] == '=' && ++attributes > kMaxXmlAttributes) {
          throw fail(start, "an element with more than " + std::to_string(kMaxXmlAttributes) +
                                " attributes: a URDF element has a few; this is not a URDF");
        }
      }
      ++i;
      if (previous != '/' && ++depth > kMaxXmlDepth)
        throw fail(start, "elements nested more than " + std::to_string(kMaxXmlDepth) +
                              " deep: a URDF nests a handful of levels (robot, link, inertial, origin); "
                              "this is not a URDF");
    }
  }
}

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

// The first element that only xacro gives a meaning to: a `xacro:` element, or a `${...}`
// expression or `$(...)` substitution in an attribute or a text. Namespace declarations such as
// `xmlns:xacro` are not xacro content: expanded URDFs keep them (the Jaco 2 file does).
const TiXmlElement* xacro_content(const TiXmlElement* root) {
  const auto has_xacro_syntax = [](const char* text) {
    const std::string_view t = text ? text : "";
    return t.find("${") != std::string_view::npos || t.find("$(") != std::string_view::npos;
  };
  std::vector<const TiXmlElement*> stack{root};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    if (std::string_view(e->Value()).starts_with("xacro:") || has_xacro_syntax(e->GetText())) return e;
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
      if (has_xacro_syntax(a->Value())) return e;
    // Reversed so that the walk meets the elements in document order (the error names the first).
    std::vector<const TiXmlElement*> children;
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) children.push_back(c);
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return nullptr;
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
  if (const auto it = children.find(link); it != children.end())
    for (const std::size_t k : it->second) r.push_back(&joints[k]);
  return r;
}

namespace {

std::string name_of(const TiXmlElement* e) { return e->Attribute("name") ? e->Attribute("name") : ""; }

// The link a joint's <parent> or <child> names, which must be a declared link.
std::string joint_link(const XmlContext& ctx, const TiXmlElement* joint, const char* role,
                       const std::map<std::string, UrdfLink>& links) {
  const TiXmlElement* e = joint->FirstChildElement(role);
  const char* link = e ? e->Attribute("link") : nullptr;
  if (!link)
    throw InputError(ctx.at(joint, "joint " + name_of(joint)),
                     std::string("no <") + role + " link=\"...\"/>: every joint connects a parent link to a child link");
  if (!links.count(link))
    throw InputError(ctx.at(e, "joint " + name_of(joint)),
                     std::string("the ") + role + " link '" + link + "' is not declared: add <link name=\"" + link +
                         "\"> or name an existing link");
  return link;
}

// The joints must make the links one tree (urdfdom checks only that one link has no parent:
// a joint from a link to itself, or a cycle away from the root, passes it and leaves links and
// joints out of its tree, which the loader then never attached). Returns the root link.
std::string check_tree(const XmlContext& ctx, const UrdfRobot& robot, const std::vector<const TiXmlElement*>& joint_elements) {
  std::map<std::string, std::size_t> parent_joint;  // link -> the joint it is the child of
  for (std::size_t k = 0; k < robot.joints.size(); ++k) {
    const UrdfJoint& j = robot.joints[k];
    if (j.parent == j.child)
      throw InputError(ctx.at(joint_elements[k], "joint " + j.name),
                       "the parent and the child are both link '" + j.child + "': a joint connects two links");
    const auto [it, first] = parent_joint.emplace(j.child, k);
    if (!first)
      throw InputError(ctx.at(joint_elements[k], "joint " + j.name),
                       "link '" + j.child + "' is already the child of joint '" + robot.joints[it->second].name +
                           "' (line " + std::to_string(robot.joints[it->second].line) +
                           "): a link has one parent joint (URDF describes a tree, not a closed chain)");
  }
  std::vector<const UrdfLink*> roots;
  for (const auto& [name, link] : robot.links)
    if (!parent_joint.count(name)) roots.push_back(&link);
  std::sort(roots.begin(), roots.end(), [](const UrdfLink* a, const UrdfLink* b) { return a->line < b->line; });
  if (roots.size() > 1)
    throw InputError({ctx.file, roots[1]->line, 0, "link " + roots[1]->name},
                     "this link and link '" + roots[0]->name + "' (line " + std::to_string(roots[0]->line) +
                         ") both have no parent joint: a URDF is one tree; connect them with a joint");
  std::set<std::string> reached;
  if (!roots.empty()) {
    std::vector<const std::string*> pending{&roots[0]->name};
    while (!pending.empty()) {
      const std::string& link = *pending.back();
      pending.pop_back();
      reached.insert(link);
      for (const UrdfJoint* j : robot.children_of(link)) pending.push_back(&j->child);
    }
  }
  // Every link has one parent joint, so a link the root does not reach lies below a cycle:
  // following its parents finds it.
  for (const auto& [name, link] : robot.links) {
    if (reached.count(name)) continue;
    std::vector<std::size_t> path;  // parent joints upwards from `name`, until one repeats
    std::set<std::size_t> seen;
    std::size_t repeat = parent_joint.at(name);
    for (; seen.insert(repeat).second; repeat = parent_joint.at(robot.joints[repeat].parent)) path.push_back(repeat);
    std::vector<std::size_t> in_cycle(std::find(path.begin(), path.end(), repeat), path.end());
    std::sort(in_cycle.begin(), in_cycle.end());  // document order: reported at the first
    std::string cycle;
    for (const std::size_t k : in_cycle) cycle += (cycle.empty() ? "" : ", ") + robot.joints[k].name;
    throw InputError(ctx.at(joint_elements[in_cycle[0]], "joint " + robot.joints[in_cycle[0]].name),
                     "joints " + cycle + " form a cycle" + (roots.empty() ? "" : " not connected to the root link '" + roots[0]->name + "'") +
                         ": a URDF describes a tree; remove one of them");
  }
  return roots.front()->name;  // there is one: with none, every link lies below a cycle
}

}  // namespace

UrdfRobot read_urdf(const std::filesystem::path& file) {
  RoundingScope rounding;
  const XmlContext ctx{file.string()};
  const std::string text = read_text(file);
  check_utf8_text(text, file.string());
  check_xml_shape(text, file.string());
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError({file.string(), doc.ErrorRow(), doc.ErrorCol()},
                     std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (!root) throw InputError({file.string()}, "empty XML document: expected <robot>");
  if (const TiXmlElement* xacro = xacro_content(root)) {
    const std::string name = file.filename().string(), expanded = expanded_urdf_name(file);
    throw InputError(ctx.at(xacro), "this is a xacro file, not a URDF: expand it first with `xacro " + name + " > " +
                                       expanded + "` (ROS: `ros2 run xacro xacro " + name + " -o " + expanded +
                                       "`) and point the model file at the result");
  }
  if (std::string(root->Value()) != "robot")
    throw InputError(ctx.at(root), "root element is <" + std::string(root->Value()) + ">, expected <robot>");

  // Every number that enters a bound is re-read from the XML, and read before urdfdom parses the
  // file: a bad one (nan, 1e999, a typo) is then reported at its line, where urdfdom would only
  // say which element it could not parse. So is the tree: urdfdom's messages have no line.
  UrdfRobot robot;
  robot.file = file;
  const auto count_check = [&](const TiXmlElement* e, std::size_t count, const char* what) {
    if (count > kMaxUrdfLinks)
      throw InputError(ctx.at(e), std::string("more than ") + std::to_string(kMaxUrdfLinks) + " " + what +
                                      ": far more than any robot has; this is not a robot's URDF");
  };
  for (const TiXmlElement* e = root->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    UrdfLink link;
    link.name = name_of(e);
    link.line = e->Row();
    if (link.name.empty()) throw InputError(ctx.at(e), "a <link> without a name: give it name=\"...\"");
    count_check(e, robot.links.size() + 1, "links");
    link.inertia = inertia_of(ctx, e, link.name);
    link.has_inertial = e->FirstChildElement("inertial") != nullptr;
    const auto [it, first] = robot.links.emplace(link.name, link);
    if (!first)
      throw InputError(ctx.at(e, "link " + link.name),
                       "a second link named '" + link.name + "' (the first is at line " + std::to_string(it->second.line) +
                           "): link names must be unique");
  }
  std::vector<const TiXmlElement*> joint_elements;
  std::set<std::string> joint_names;
  for (const TiXmlElement* e = root->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    UrdfJoint j;
    j.name = name_of(e);
    j.line = e->Row();
    if (j.name.empty()) throw InputError(ctx.at(e), "a <joint> without a name: give it name=\"...\"");
    count_check(e, robot.joints.size() + 1, "joints");
    if (!joint_names.insert(j.name).second)
      throw InputError(ctx.at(e, "joint " + j.name), "a second joint named '" + j.name + "': joint names must be unique");
    j.parent = joint_link(ctx, e, "parent", robot.links);
    j.child = joint_link(ctx, e, "child", robot.links);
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
  for (std::size_t k = 0; k < robot.joints.size(); ++k) robot.children[robot.joints[k].parent].push_back(k);
  if (robot.links.empty()) throw InputError(ctx.at(root), "no <link>: a URDF describes at least one link");
  robot.root_link = check_tree(ctx, robot, joint_elements);

  // Joint kinds as urdfdom understands them.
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
  }
  return robot;
}

}  // namespace fbv
