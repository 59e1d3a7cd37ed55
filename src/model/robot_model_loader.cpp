// Model file (YAML, docs/model-format.md) → RobotModel: passive virtual joints above the URDF
// root, the active arm, locked and fixed joints merged into rigid bodies, gravity, preload,
// suspension matrices and the domain.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>

#include "fbv/io/input_error.hpp"
#include "fbv/linalg/symmetric_eigen_bounds.hpp"
#include "fbv/model/robot_model.hpp"
#include "fbv/model/urdf_reader.hpp"
#include "fbv/model/yaml_input.hpp"

namespace fbv {
namespace {

Placement<Interval> compose(const Placement<Interval>& a, const Placement<Interval>& b) {
  return {a.rotation * b.rotation, a.rotation * b.translation + a.translation};
}

Placement<Interval> joint_motion(JointType type, const Vector3<Interval>& axis, const Interval& q) {
  Placement<Interval> m;
  if (type == JointType::kRevolute)
    m.rotation = rotation_about_axis(axis, q);
  else
    m.translation = axis * q;
  return m;
}

// H and its derivatives grow as the square and the cube of the coordinates: the cap keeps every
// command's memory and time bounded on any input (the rover has 9).
constexpr std::size_t kMaxCoordinates = 64;

JointType joint_type_of(UrdfJoint::Kind k) {
  return k == UrdfJoint::Kind::kPrismatic ? JointType::kPrismatic : JointType::kRevolute;
}

// The candidate a mistyped `name` most likely meant: a few edits away, or the full name of which
// `name` is the tail (`joint_1` for `j2n6s300_joint_1`, as vendors prefix their joints).
std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 4) + 1;
  for (const auto& c : candidates) {
    const bool tail = name.size() >= 3 && c.size() > name.size() && c.ends_with(name);  // "1" is no name's tail
    const std::size_t d = tail ? 1 : edit_distance(name, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  return best;
}

class Loader {
 public:
  Loader(const std::filesystem::path& file, const ModelLoadOptions& options) : in_(file), options_(options) {}

  RobotModel load() {
    RoundingScope rounding;
    const YAML::Node& root = in_.root();
    in_.require_map(root, "model file");
    in_.allow_keys(root, {"urdf", "passive", "active", "locked", "gravity", "preload", "suspension",
                          "parameters", "name", "link_override", "payload", "base", "mount"});
    model_.model_file = in_.file();
    model_.input_files.push_back(in_.file());
    const std::filesystem::path urdf_path = in_.relative_path(in_.require(root, "urdf"));
    model_.urdf_file = urdf_path;
    model_.input_files.push_back(urdf_path);
    urdf_ = read_urdf(urdf_path);
    model_.name = root["name"] ? in_.text(root["name"]) : urdf_.name;

    read_parameters(root["parameters"]);
    read_passive(root["passive"]);
    read_active(in_.require(root, "active"));
    read_locked(root["locked"]);
    check_every_moving_joint_is_declared(root["active"]);
    model_.rigid.gravity = in_.vector3(in_.require(root, "gravity"), "gravity");
    read_link_overrides(root["link_override"]);
    read_base(root["base"]);
    read_mount(root["mount"]);
    read_payload(root["payload"]);
    build_tree();
    warn_of_massless_moving_links();
    place_payload(root["payload"]);
    read_preload(root["preload"]);
    read_suspension(root["suspension"]);
    warn_of_suspension_at_rest();
    return std::move(model_);
  }

 private:
  void read_parameters(const YAML::Node& node) {
    if (!node) return;
    in_.require_map(node, "parameters");
    for (const auto& kv : node) model_.parameters[in_.key(kv.first)] = in_.number_or_range(kv.second, "parameter");
  }

  void read_passive(const YAML::Node& node) {
    if (!node) return;
    in_.require_sequence(node, "passive");
    for (const auto& p : node) {
      in_.require_map(p, "passive joint");
      in_.allow_keys(p, {"name", "type", "axis", "range"});
      Coordinate c;
      c.name = in_.text(in_.require(p, "name"));
      c.role = CoordinateRole::kPassive;
      const std::string type = in_.text(in_.require(p, "type"));
      if (type == "prismatic")
        c.type = JointType::kPrismatic;
      else if (type == "revolute")
        c.type = JointType::kRevolute;
      else
        throw in_.error(p["type"], "passive joint type '" + type + "' is not prismatic or revolute");
      const Vector3<Interval> axis = in_.vector3(in_.require(p, "axis"), "axis");
      const Interval norm = sqrt(axis.squaredNorm());
      if (!certainly_gt(norm, Interval(0.0))) throw in_.error(p["axis"], "axis is zero: give a direction");
      passive_axes_.push_back(axis / norm);
      for (int k = 0; k < 3; ++k) c.axis[k] = passive_axes_.back()[k].midpoint();
      c.range = in_.range(in_.require(p, "range"), "range");
      c.range_source = "model file";
      add_coordinate(c, p);
    }
    model_.n_passive = static_cast<int>(model_.coordinates.size());
  }

  void read_active(const YAML::Node& node) {
    in_.require_sequence(node, "active");
    if (node.size() == 0) throw in_.error(node, "no active joints: list the arm's actuated URDF joints");
    for (const auto& a : node) {
      std::string name;
      std::optional<Interval> range;
      if (a.IsScalar()) {
        name = in_.text(a);
      } else {
        in_.require_map(a, "active joint");
        in_.allow_keys(a, {"name", "range"});
        name = in_.text(in_.require(a, "name"));
        if (a["range"]) range = in_.range(a["range"], "range");
      }
      const UrdfJoint* j = urdf_.joint(name);
      if (!j) {
        unknown_joints_.push_back({name, a});
        continue;
      }
      if (j->kind == UrdfJoint::Kind::kFixed)
        throw in_.error(a, "joint '" + name + "' is fixed in the URDF and cannot be active");
      Coordinate c;
      c.name = name;
      c.role = CoordinateRole::kActive;
      c.type = joint_type_of(j->kind);
      for (int k = 0; k < 3; ++k) c.axis[k] = j->axis[k].midpoint();
      if (range) {
        c.range = *range;
        c.range_source = "model file";
      } else if (j->kind == UrdfJoint::Kind::kContinuous) {
        c.range = Interval(-Interval::pi().upper(), Interval::pi().upper());
        c.range_source = "continuous joint: [-pi, pi]";
      } else if (j->lower && j->upper) {
        c.range = Interval(j->lower->lower(), j->upper->upper());
        c.range_source = "URDF limit";
      } else {
        throw in_.error(a, "joint '" + name + "' has no <limit lower upper>: give `range: [lo, hi]`");
      }
      add_coordinate(c, a);
    }
    model_.n_active = static_cast<int>(model_.coordinates.size()) - model_.n_passive;
  }

  void read_locked(const YAML::Node& node) {
    if (!node) return;
    in_.require_map(node, "locked");
    for (const auto& kv : node) {
      const std::string name = in_.key(kv.first);
      const UrdfJoint* j = urdf_.joint(name);
      if (!j) {
        unknown_joints_.push_back({name, kv.first});
        continue;
      }
      if (model_.coordinate_index(name) >= 0) throw in_.error(kv.first, "joint '" + name + "' is both active and locked");
      const Interval value = in_.number(kv.second, "locked value");
      // The rigid body of a locked joint is built at its value: outside the limits the arm is in a
      // pose it cannot take, so no bound on it is about the real arm.
      if (j->lower && j->upper && (value.upper() < j->lower->lower() || value.lower() > j->upper->upper()))
        throw in_.error(kv.second, "locked value " + in_.text(kv.second) + " of joint '" + name + "' is outside its <limit> [" +
                                       fmt::format("{:.10g}", j->lower->midpoint()) + ", " + fmt::format("{:.10g}", j->upper->midpoint()) + "] (" +
                                       urdf_.file.filename().string() + " line " + std::to_string(j->line) +
                                       "): lock it at a value inside the limits");
      model_.locked.push_back({name, value});
    }
  }

  void add_coordinate(const Coordinate& c, const YAML::Node& where) {
    if (model_.coordinate_index(c.name) >= 0) throw in_.error(where, "coordinate '" + c.name + "' is declared twice");
    if (model_.coordinates.size() == kMaxCoordinates)
      throw in_.error(where, "more than " + std::to_string(kMaxCoordinates) +
                                 " coordinates: the branch and bound splits boxes of every coordinate, and far fewer "
                                 "already take hours; lock the joints that do not matter (`locked:`)");
    model_.coordinates.push_back(c);
  }

  // One error for every name in `active:`/`locked:` that is no URDF joint and every moving URDF
  // joint that is neither (a user fixing them one run at a time would need as many runs), at the
  // first unknown name, else at `active:`, the list the joints are missing from. An unknown name
  // close to a joint is most likely that joint mistyped: "did you mean" names it.
  void check_every_moving_joint_is_declared(const YAML::Node& active) const {
    std::vector<std::string> undeclared, joint_names;
    for (const auto& j : urdf_.joints) {
      joint_names.push_back(j.name);
      if (j.kind == UrdfJoint::Kind::kFixed || model_.coordinate_index(j.name) >= 0 || locked_value(j.name)) continue;
      undeclared.push_back("'" + j.name + "' (line " + std::to_string(j.line) + ")");
    }
    if (unknown_joints_.empty() && undeclared.empty()) return;
    std::string message;
    for (const auto& u : unknown_joints_) {
      message += (message.empty() ? "" : "; ") + std::string("no joint '") + u.name + "' in " + urdf_.file.filename().string();
      if (const auto close = closest_name(u.name, joint_names)) message += " (did you mean '" + *close + "'?)";
    }
    if (!undeclared.empty()) {
      std::string list;
      for (const auto& u : undeclared) list += (list.empty() ? "" : ", ") + u;
      message += (message.empty() ? "" : "; ") + std::string("URDF joints neither active nor locked: ") + list +
                 " in " + urdf_.file.filename().string() + ": add each to `active:` or to `locked: {name: value}`";
    }
    if (!unknown_joints_.empty()) message += joint_list();
    throw in_.error(unknown_joints_.empty() ? active : unknown_joints_.front().where, message);
  }

  // A link that moves but has no <inertial> gets no mass: right for a frame-only link (an end
  // effector frame), wrong for a link whose inertial data was forgotten. All in one warning, at
  // the first of them in the URDF.
  void warn_of_massless_moving_links() {
    if (massless_moving_links_.empty()) return;
    std::sort(massless_moving_links_.begin(), massless_moving_links_.end(),
              [](const UrdfLink* a, const UrdfLink* b) { return a->line < b->line; });
    std::string list;
    for (const UrdfLink* l : massless_moving_links_)
      list += (list.empty() ? "" : ", ") + ("'" + l->name + "' (line " + std::to_string(l->line) + ")");
    warn({urdf_.file.string(), massless_moving_links_.front()->line},
         "moving links without <inertial>: " + list +
             ": fbverify gives them no mass; add <inertial> to any that has one (frame-only links need none)");
  }

  // A K_s that is not positive definite at rest makes the rest point no stable equilibrium of the
  // springs, and a B_s that is not damps some passive motion not at all: both are more often a sign
  // or unit mistake than a real suspension, yet the theorem can still be stated for them.
  void warn_of_suspension_at_rest() {
    const Suspension& s = model_.suspension;
    if (s.n == 0) return;
    const std::vector<Interval> rest(s.n, Interval(0.0));
    for (int i = 0; i < s.n; ++i)
      if (!model_.coordinates[i].range.contains(0.0)) return;  // no rest point in the domain to look at
    for (const bool stiffness : {true, false}) {
      const IntervalMatrixX m = symmetric_part(stiffness ? s.stiffness_at<Interval>(rest) : s.damping_at<Interval>(rest));
      if (certainly_positive_definite(m)) continue;
      SourceLocation at = (stiffness ? s.stiffness_at_source : s.damping_at_source).front();
      at.column = 0;
      at.context = stiffness ? "suspension stiffness" : "suspension damping";
      // The enclosure of the smallest eigenvalue: below 0 at its top, the matrix is certainly not
      // positive definite; straddling 0, its parameter ranges leave it undecided.
      const EigenvalueBounds bounds = symmetric_eigenvalue_bounds(m);
      warn(at, std::string(stiffness ? "K_s" : "B_s") + " is not positive definite at the rest point x_p = 0 (the smallest " +
                   "eigenvalue of its symmetric part lies in [" + fmt::format("{:.6g}, {:.6g}", bounds.min_lower, bounds.min_upper) +
                   "]): " +
                   (stiffness ? "the springs do not hold the base at rest" : "some passive motion is not damped") +
                   "; check the signs and units of the entries");
    }
  }

  void warn(const SourceLocation& where, const std::string& message) {
    if (options_.strict) throw InputError(where, message + " (an error with --strict)");
    model_.warnings.push_back({where, message});
  }

  const Interval* locked_value(const std::string& name) const {
    for (const auto& l : model_.locked)
      if (l.name == name) return &l.value;
    return nullptr;
  }

  // Passive chain from the world, then the URDF tree from its root link, merging links attached
  // by fixed or locked joints into the body they ride on.
  void build_tree() {
    Model& m = model_.rigid;
    for (int k = 0; k < model_.n_passive; ++k) {
      Model::Joint j;
      j.name = model_.coordinates[k].name;
      j.type = model_.coordinates[k].type;
      j.parent = k - 1;
      j.axis = passive_axes_[k];
      j.coordinate = k;
      m.joints.push_back(j);
      m.bodies.emplace_back();
    }
    const int root_body = model_.n_passive - 1;  // -1: the root link is the fixed world
    if (model_.base) m.bodies[root_body] += *model_.base;  // read_base ensured root_body >= 0
    // Depth first with an explicit stack (a chain of fixed joints is as deep as the URDF has
    // links), in the order a recursion would take: a joint's rigid-body index is given when its
    // edge is taken, so the model (and every certificate's hash of it) does not depend on how
    // the walk is written.
    std::vector<Edge> pending;
    attach_link(urdf_.root_link, root_body, model_.mount ? model_.mount->placement : Placement<Interval>{}, pending);
    while (!pending.empty()) {
      const Edge e = std::move(pending.back());
      pending.pop_back();
      const UrdfJoint* j = e.joint;
      const Placement<Interval> joint_frame = compose(e.in_body, j->origin);
      const int coordinate = model_.coordinate_index(j->name);
      if (coordinate >= 0) {
        Model::Joint mj;
        mj.name = j->name;
        mj.type = joint_type_of(j->kind);
        mj.parent = e.body;
        mj.placement = joint_frame;
        mj.axis = j->axis;
        mj.coordinate = coordinate;
        model_.rigid.joints.push_back(mj);
        model_.rigid.bodies.emplace_back();
        attach_link(j->child, model_.rigid.nq() - 1, Placement<Interval>{}, pending);
      } else if (const Interval* value = locked_value(j->name)) {
        attach_link(j->child, e.body, compose(joint_frame, joint_motion(joint_type_of(j->kind), j->axis, *value)), pending);
      } else {
        attach_link(j->child, e.body, joint_frame, pending);  // fixed
      }
    }
    // read_urdf proves the joints one tree, so every declared coordinate has its joint now; the
    // dynamics index the coordinates by joint, and a missing one would corrupt memory.
    if (m.nq() != model_.nq())
      throw std::logic_error("fbverify bug: " + std::to_string(model_.nq() - m.nq()) + " coordinates were not attached");
    model_.total_mass = model_.base ? model_.base->mass : Interval(0.0);
    for (const auto& [name, mass] : model_.link_masses) model_.total_mass += mass;
  }

  // A joint below a link already attached: `body` carries that link at `in_body`.
  struct Edge {
    const UrdfJoint* joint;
    int body;
    Placement<Interval> in_body;
  };

  // Adds `link`'s inertia to `body` (-1: the world) at `in_body`, and its joints to `pending`.
  void attach_link(const std::string& link, int body, const Placement<Interval>& in_body, std::vector<Edge>& pending) {
    const UrdfLink& l = urdf_.links.at(link);
    model_.link_masses[link] = l.inertia.mass;
    if (body >= 0 && !l.has_inertial) massless_moving_links_.push_back(&l);
    if (body >= 0) model_.rigid.bodies[body] += act(in_body, l.inertia);
    if (model_.payload && model_.payload->link == link) {
      model_.payload->body = body;
      model_.payload->in_body = in_body;
    }
    const std::vector<const UrdfJoint*> children = urdf_.children_of(link);
    for (auto j = children.rbegin(); j != children.rend(); ++j) pending.push_back({*j, body, in_body});  // first on top
  }

  // `link_override: {LINK: {mass, com, inertia}}` replaces a URDF link's inertial data (e.g. a
  // variant of the last link carrying a known payload, as the original authors gave it).
  void read_link_overrides(const YAML::Node& node) {
    if (!node) return;
    in_.require_map(node, "link_override");
    for (const auto& kv : node) {
      const std::string name = in_.key(kv.first);
      auto it = urdf_.links.find(name);
      if (it == urdf_.links.end()) throw in_.error(kv.first, "no link '" + name + "' in " + urdf_.file.string() + link_list());
      it->second.inertia = read_body(kv.second, "link_override");
      it->second.has_inertial = true;
    }
  }

  // `{mass, com, inertia}`: a rigid body in its frame (COM in that frame, inertia about the COM).
  Inertia<Interval> read_body(const YAML::Node& o, const std::string& what) const {
    in_.require_map(o, what);
    in_.allow_keys(o, {"mass", "com", "inertia"});
    const Interval mass = in_.number(in_.require(o, "mass"), "mass");
    if (mass.lower() < 0.0) throw in_.error(o["mass"], "negative mass: masses must be >= 0");
    const Vector3<Interval> com = in_.vector3(in_.require(o, "com"), "com");
    const YAML::Node inertia = in_.require(o, "inertia");
    in_.require_map(inertia, "inertia");
    in_.allow_keys(inertia, {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"});
    RoundingScope rounding;
    return inertia_from_com(mass, com, read_tensor(inertia));
  }

  // `base:` is the body the passive joints move, so without them it would be the fixed world.
  void read_base(const YAML::Node& node) {
    if (!node) return;
    if (model_.n_passive == 0)
      throw in_.error(node, "`base:` needs passive coordinates: it is the body they move (without them, leave it out)");
    model_.base = read_body(node, "base");
  }

  // `mount: {xyz, rpy}`, URDF-style (each absent entry zero): the URDF root link's frame in the base frame.
  void read_mount(const YAML::Node& node) {
    if (!node) return;
    in_.require_map(node, "mount");
    in_.allow_keys(node, {"xyz", "rpy"});
    Mount m;
    m.xyz = node["xyz"] ? in_.vector3(node["xyz"], "mount xyz") : Vector3<Interval>::Zero();
    m.rpy = node["rpy"] ? in_.vector3(node["rpy"], "mount rpy") : Vector3<Interval>::Zero();
    m.placement = {rotation_from_rpy(m.rpy[0], m.rpy[1], m.rpy[2]), m.xyz};
    model_.mount = m;
  }

  // A rotational inertia about a COM, URDF-style entries (off-diagonal ones default to 0).
  Matrix3<Interval> read_tensor(const YAML::Node& node) const {
    auto entry = [&](const char* key, bool required) {
      if (!node[key]) {
        if (required) throw in_.error(node, std::string("missing `") + key + "`: give ixx, iyy, izz (and ixy, ixz, iyz)");
        return Interval(0.0);
      }
      return in_.number(node[key], key);
    };
    const Interval ixx = entry("ixx", true), iyy = entry("iyy", true), izz = entry("izz", true);
    const Interval ixy = entry("ixy", false), ixz = entry("ixz", false), iyz = entry("iyz", false);
    Matrix3<Interval> t;
    t << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    if (const auto smallest = negative_principal_moment(t))
      throw in_.error(node, "inertia tensor is not positive semi-definite (smallest eigenvalue " + std::to_string(*smallest) +
                                "): check the signs of ixy, ixz, iyz");
    return t;
  }

  // A number (a point range) or `[lo, hi]`, keeping the enclosures of both decimal ends.
  DecimalRange decimal_range(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence()) {
      const Interval x = in_.number(node, what);
      return {x, x};
    }
    if (node.size() != 2) throw in_.error(node, what + " must be a number or `[lo, hi]`");
    const DecimalRange r{in_.number(node[0], what), in_.number(node[1], what)};
    if (r.low.lower() > r.high.upper()) throw in_.error(node, what + " is empty: lo > hi");
    return r;
  }

  // `payload: {link, mass, com, inertia}`; its body and placement are known once the tree is built.
  void read_payload(const YAML::Node& node) {
    if (!node) return;
    in_.require_map(node, "payload");
    in_.allow_keys(node, {"link", "mass", "com", "inertia"});
    Payload p;
    p.link = in_.text(in_.require(node, "link"));
    if (!urdf_.links.count(p.link)) throw in_.error(node["link"], "no link '" + p.link + "' in " + urdf_.file.string() + link_list());
    p.mass = decimal_range(in_.require(node, "mass"), "payload mass");
    if (p.mass.low.lower() < 0.0) throw in_.error(node["mass"], "negative payload mass: masses must be >= 0");
    const YAML::Node com = in_.require(node, "com");
    if (!com.IsSequence() || com.size() != 3)
      throw in_.error(com, "payload com must be three entries [x, y, z], each a number or `[lo, hi]` (m, link frame)");
    for (int k = 0; k < 3; ++k) p.com[k] = decimal_range(com[k], "payload com");
    const YAML::Node inertia = in_.require(node, "inertia");
    in_.require_map(inertia, "payload inertia");
    if (inertia["radius"]) {
      in_.allow_keys(inertia, {"radius"});
      p.radius = in_.number(inertia["radius"], "payload radius");
      if (p.radius.lower() < 0.0) throw in_.error(inertia["radius"], "negative radius: give the payload's extent, >= 0 m");
    } else {
      in_.allow_keys(inertia, {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"});
      p.tensor = read_tensor(inertia);
    }
    model_.payload = p;
  }

  void place_payload(const YAML::Node& node) {
    if (!model_.payload) return;
    if (model_.payload->body < 0)
      throw in_.error(node["link"], "link '" + model_.payload->link + "' is fixed to the world: a payload there moves nothing");
    model_.payload->unloaded = model_.rigid.bodies[model_.payload->body];
    model_ = with_payload(model_, *model_.payload);
  }

  // The preload cancels the constant weight term of translational passive coordinates that
  // carry the whole robot (prismatic joints before any revolute one): there dP_g/dx_i is
  // -total_mass * (gravity . axis), independent of the configuration.
  void read_preload(const YAML::Node& node) {
    if (model_.n_passive == 0) {
      if (node) throw in_.error(node, "`preload:` needs passive coordinates");
      return;
    }
    if (!node)
      throw InputError({in_.file().string(), 0, 0, "model file"},
                       "missing `preload:`: say which translational passive coordinates the spring "
                       "preload relieves of the weight, e.g. `preload: {cancel_weight: [z]}`, or "
                       "`preload: {cancel_weight: []}` for none");
    in_.require_map(node, "preload");
    in_.allow_keys(node, {"cancel_weight"});
    const YAML::Node list = in_.require(node, "cancel_weight");
    in_.require_sequence(list, "cancel_weight");
    for (const auto& item : list) {
      const std::string name = in_.text(item);
      const int k = model_.coordinate_index(name);
      if (k < 0 || k >= model_.n_passive) throw in_.error(item, "'" + name + "' is not a passive coordinate");
      if (model_.coordinates[k].type != JointType::kPrismatic)
        throw in_.error(item, "'" + name + "' is a revolute passive joint: only a translational coordinate has a "
                                           "constant weight term that a preload can cancel");
      for (int i = 0; i < k; ++i)
        if (model_.coordinates[i].type != JointType::kPrismatic)
          throw in_.error(item, "'" + name + "' comes after the revolute passive joint '" + model_.coordinates[i].name +
                                    "': its weight term is not constant, so a preload cannot cancel it");
      model_.weight_cancelled.push_back(k);
      model_.cancelled_weight.push_back(-(model_.total_mass * model_.rigid.gravity.dot(passive_axes_[k])));
    }
  }

  void read_suspension(const YAML::Node& node) {
    const int n = model_.n_passive;
    if (n == 0) {
      if (node) throw in_.error(node, "`suspension:` needs passive coordinates");
      return;
    }
    if (!node)
      throw InputError({in_.file().string(), 0, 0, "model file"},
                       "missing `suspension:` (stiffness and damping over the passive coordinates)");
    in_.require_map(node, "suspension");
    in_.allow_keys(node, {"file", "coordinates", "stiffness", "damping"});
    Suspension& s = model_.suspension;
    s.n = n;
    std::vector<std::string> model_names;
    for (int i = 0; i < n; ++i) model_names.push_back(model_.coordinates[i].name);

    YamlInput* source = &in_;
    std::optional<YamlInput> external;
    YAML::Node matrices = node;
    // Entry (i, j) of the model-ordered matrix is entry (order[i], order[j]) of the source.
    std::vector<int> order(n);
    std::vector<std::string> variables = model_names;
    for (int i = 0; i < n; ++i) order[i] = i;
    std::map<std::string, Interval> parameters;

    if (node["file"]) {
      const std::filesystem::path path = in_.relative_path(node["file"]);
      external.emplace(path);
      source = &*external;
      model_.input_files.push_back(path);
      s.file = path;
      matrices.reset(external->root());  // reset: operator= would write into `node`
      source->require_map(matrices, "suspension file");
      if (const YAML::Node p = matrices["parameters"]) {
        source->require_map(p, "parameters");
        for (const auto& kv : p) parameters[source->key(kv.first)] = source->number_or_range(kv.second, "parameter");
      }
      const YAML::Node file_coords = source->require(matrices, "coordinates");
      source->require_sequence(file_coords, "coordinates");
      if (static_cast<int>(file_coords.size()) != n)
        throw source->error(file_coords, "the file has " + std::to_string(file_coords.size()) +
                                             " coordinates but the model has " + std::to_string(n) + " passive ones");
      std::map<std::string, std::string> to_model;  // file name -> passive coordinate name
      if (const YAML::Node map = node["coordinates"]) {
        in_.require_map(map, "coordinates");
        for (const auto& kv : map) to_model[in_.key(kv.first)] = in_.text(kv.second);
      }
      for (int f = 0; f < n; ++f) {
        const std::string file_name = source->text(file_coords[f]);
        const std::string model_name = to_model.count(file_name) ? to_model[file_name] : file_name;
        const auto it = std::find(model_names.begin(), model_names.end(), model_name);
        if (it == model_names.end())
          throw in_.error(node["coordinates"] ? node["coordinates"] : node,
                          "suspension coordinate '" + file_name + "' maps to '" + model_name +
                              "', which is not a passive coordinate: map it with `coordinates: {" + file_name + ": <passive name>}`");
        const int i = static_cast<int>(it - model_names.begin());
        order[i] = f;
        variables[i] = file_name;
      }
    } else {
      s.file = in_.file();
    }
    for (const auto& [k, v] : model_.parameters) parameters[k] = v;  // the model file overrides
    s.stiffness = read_matrix(*source, source->require(matrices, "stiffness"), "stiffness", order, variables, parameters,
                              s.stiffness_at_source);
    s.damping = read_matrix(*source, source->require(matrices, "damping"), "damping", order, variables, parameters,
                            s.damping_at_source);
    check_suspension_domain(model_);
  }

  std::vector<Expression> read_matrix(YamlInput& src, const YAML::Node& rows, const std::string& what,
                                      const std::vector<int>& order, const std::vector<std::string>& variables,
                                      const std::map<std::string, Interval>& parameters,
                                      std::vector<SourceLocation>& where_of) {
    const int n = static_cast<int>(order.size());
    src.require_sequence(rows, what);
    if (static_cast<int>(rows.size()) != n)
      throw src.error(rows, what + " has " + std::to_string(rows.size()) + " rows, expected " + std::to_string(n));
    for (const auto& r : rows) {
      src.require_sequence(r, what + " row");
      if (static_cast<int>(r.size()) != n)
        throw src.error(r, what + " row has " + std::to_string(r.size()) + " entries, expected " + std::to_string(n));
    }
    std::vector<Expression> out;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const YAML::Node e = rows[order[i]][order[j]];
        SourceLocation where = src.location(e);
        where.context = what + "[" + std::to_string(order[i]) + "][" + std::to_string(order[j]) + "]";
        out.push_back(Expression::parse(src.text(e), variables, parameters, where));
        where_of.push_back(where);
      }
    return out;
  }

  std::string link_list() const {
    std::string s = " (its links:";
    for (const auto& [name, link] : urdf_.links) s += " " + name;
    return s + ")";
  }

  std::string joint_list() const {
    std::string s = " (its joints:";
    for (const auto& j : urdf_.joints) s += " " + j.name;
    return s + ")";
  }

  struct UnknownJoint {
    std::string name;
    YAML::Node where;
  };

  YamlInput in_;
  ModelLoadOptions options_;
  UrdfRobot urdf_;
  RobotModel model_;
  std::vector<Vector3<Interval>> passive_axes_;
  std::vector<UnknownJoint> unknown_joints_;           // in `active:` or `locked:`, reported together
  std::vector<const UrdfLink*> massless_moving_links_;
};

}  // namespace

std::vector<Interval> RobotModel::domain() const {
  std::vector<Interval> d;
  for (const auto& c : coordinates) d.push_back(c.range);
  return d;
}

int RobotModel::coordinate_index(const std::string& n) const {
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (coordinates[i].name == n) return static_cast<int>(i);
  return -1;
}

RobotModel load_robot_model(const std::filesystem::path& model_file, const ModelLoadOptions& options) {
  return Loader(model_file, options).load();
}

std::string coordinate_values(const RobotModel& robot, const Eigen::VectorXd& x, int first, int digits) {
  std::string s;
  for (Eigen::Index i = 0; i < x.size(); ++i) s += fmt::format(" {}={:.{}g}", robot.coordinates[first + i].name, x[i], digits);
  return s;
}

RobotModel with_passive_domain_scaled(const RobotModel& robot, double s) {
  RobotModel r = robot;
  RoundingScope rounding;
  for (int i = 0; i < r.n_passive; ++i) r.coordinates[i].range = r.coordinates[i].range * Interval(s);
  check_suspension_domain(r);
  return r;
}

void check_suspension_domain(const RobotModel& robot) {
  RoundingScope rounding;
  std::vector<Interval> passive;
  for (int i = 0; i < robot.n_passive; ++i) passive.push_back(robot.coordinates[i].range);
  const Suspension& s = robot.suspension;
  for (const auto* entries : {&s.stiffness, &s.damping}) {
    const auto& where = entries == &s.stiffness ? s.stiffness_at_source : s.damping_at_source;
    for (std::size_t k = 0; k < entries->size(); ++k) {
      const auto v = (*entries)[k].domain_violation(passive);
      if (!v) continue;
      SourceLocation at = where[k];
      at.column = v->column;
      at.column_in_context = true;
      throw InputError(at, "`" + (*entries)[k].text() + "`: at column " + std::to_string(v->column) + ", " + v->what +
                               ": interval bounds would enclose only the part where it is defined, so no bound over "
                               "the passive domain could be trusted; rewrite the entry so that it is defined on the "
                               "whole domain, or narrow the passive ranges");
    }
  }
}

}  // namespace fbv
