// Gains files -> Gains: the fbverify format (matrices over the active joints) and ROS 1 / ROS 2
// controller configurations (diagonal gains found by joint name), with a finding wherever the
// controller that would run differs from the PID the theorem is about.
#include "fbv/gains/gains.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <string_view>

#include "fbv/model/yaml_input.hpp"
#include "fbv/linalg/symmetric_eigen_bounds.hpp"

namespace fbv {
namespace {

using Severity = LintFinding::Severity;
constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr std::initializer_list<const char*> kFbverifyKeys = {"model", "alpha", "joints",
                                                              "K_P",   "K_I",   "K_D"};
constexpr std::array<const char*, 3> kMatrixNames = {"K_P", "K_I", "K_D"};
constexpr std::array<const char*, 3> kPidKeys = {"p", "i", "d"};  // the diagonals of the above

std::array<IntervalMatrixX*, 3> matrices_of(Gains& g) { return {&g.K_P, &g.K_I, &g.K_D}; }

// For messages: the number itself when exact, else a decimal close to the user's.
std::string show(const Interval& x) {
  if (x == Interval(0.0)) return "0";  // also -0, which negated clamps produce
  return x.is_point() ? fmt::format("{}", x.lower()) : fmt::format("{:.10g}", x.midpoint());
}

// One load: the file, the model it is read for, and the findings so far.
class Context {
 public:
  Context(const std::filesystem::path& file, const RobotModel& model) : in(file), model(model) {}

  YamlInput in;
  const RobotModel& model;
  std::vector<LintFinding> lint;

  void add(const YAML::Node& at, Severity severity, std::string message) {
    const SourceLocation w = in.location(at);
    lint.push_back({w.file, w.line, std::move(message), severity});
  }

  int n() const { return model.n_active; }

  // The index among the active joints, -1 if `joint` is not one.
  int active_index(const std::string& joint) const {
    const int k = model.coordinate_index(joint);
    return k >= model.n_passive ? k - model.n_passive : -1;
  }

  std::string active_list() const {
    std::string s;
    for (int k = model.n_passive; k < model.nq(); ++k)
      s += (s.empty() ? "" : ", ") + model.coordinates[k].name;
    return s;
  }

  std::string not_active_because(const std::string& joint) const {
    for (const auto& l : model.locked)
      if (l.name == joint)
        return joint + " is locked in the model at " + show(l.value) +
               " (the certificate assumes it does not move)";
    if (model.coordinate_index(joint) >= 0) return joint + " is a passive coordinate of the model";
    return joint + " is not a joint of the model";
  }

  // yaml-cpp answers a lookup with the first of two equal keys and ROS with the last: the gains
  // fbverify certifies would not be the ones that run.
  void reject_duplicate_keys(const YAML::Node& map) const {
    std::set<std::string> seen;
    for (const auto& kv : map)
      if (!seen.insert(in.key(kv.first)).second)
        throw in.error(kv.first, "`" + kv.first.Scalar() +
                                     "` appears twice in this mapping: ROS takes the last one and "
                                     "fbverify would read the first; keep one");
  }
};

// `value`, read at `node` for the gain `what`, if its magnitude is physical.
Interval physical_gain(const Context& c, const YAML::Node& node, const Interval& value, const std::string& what) {
  if (value.magnitude() > kMaxGainMagnitude)
    throw c.in.error(node, fmt::format("{} = {} is beyond {:g} in magnitude, far above any physical gain, and the "
                                       "conditions' bounds would overflow: give the gain in SI units (N m/rad, N/m)",
                                       what, c.in.text(node), kMaxGainMagnitude));
  return value;
}

Interval gain_number(const Context& c, const YAML::Node& node, const std::string& what) {
  return physical_gain(c, node, c.in.number(node, what), what);
}

bool is_fbverify_file(const YAML::Node& root) {
  return std::any_of(kFbverifyKeys.begin(), kFbverifyKeys.end(),
                     [&](const char* key) { return bool(root[key]); });
}

// ---- fbverify format --------------------------------------------------------------------

// The digits without leading or trailing zeros and the power of ten of the first one, so that
// "70", "70.0" and "7e1" compare equal; nullopt for anything that is not a decimal literal (or
// whose exponent is too long to compare).
std::optional<std::string> canonical_decimal(std::string_view s) {
  std::size_t i = 0;
  const bool negative = i < s.size() && s[i] == '-';
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  auto digit = [&] { return i < s.size() && s[i] >= '0' && s[i] <= '9'; };
  std::string digits;
  long long point = 0;  // digits before the decimal point
  for (; digit(); ++i, ++point) digits += s[i];
  if (i < s.size() && s[i] == '.')
    for (++i; digit(); ++i) digits += s[i];
  if (digits.empty()) return std::nullopt;
  long long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    const bool negative_exponent = i < s.size() && s[i] == '-';
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digit()) return std::nullopt;
    for (; digit(); ++i) {
      if (exponent > 1'000'000'000'000LL) return std::nullopt;
      exponent = exponent * 10 + (s[i] - '0');
    }
    if (negative_exponent) exponent = -exponent;
  }
  if (i != s.size()) return std::nullopt;
  const std::size_t first = digits.find_first_not_of('0');
  if (first == std::string::npos) return "0";
  digits = digits.substr(first, digits.find_last_not_of('0') + 1 - first);
  point -= static_cast<long long>(first);
  return (negative ? "-0." : "0.") + digits + "e" + std::to_string(point + exponent);
}

// A matrix entry, with what it is exactly: its canonical decimal, or its expression's text.
struct Entry {
  Interval value;
  std::string exact;
};

Entry read_entry(const Context& c, const YAML::Node& node, const std::string& what) {
  Entry e{gain_number(c, node, what), {}};
  const std::string text = c.in.text(node);
  if (const auto d = canonical_decimal(text)) {
    e.exact = *d;
  } else {
    e.exact = "=";
    std::copy_if(text.begin(), text.end(), std::back_inserter(e.exact), [](char ch) { return ch != ' '; });
  }
  return e;
}

// Equal as numbers, not merely as enclosures (two decimals 1e-20 apart share one): the same
// exact form, or the same point enclosure, which is the number itself.
bool same_number(const Entry& a, const Entry& b) {
  return a.exact == b.exact || (a.value.is_point() && a.value == b.value);
}

void lint_definiteness(Context& c, const IntervalMatrixX& k, const std::string& name,
                       const YAML::Node& at, const std::string& detail) {
  if (certainly_positive_definite(k)) return;
  c.add(at, Severity::kWarning,
        name + " is not positive definite" + detail +
            ": condition (45) requires K_P, K_I and K_D positive definite (lambda_min(K_I) > 0), "
            "so these gains will not be certified");
}

// order[a] = the model's active index of the a-th joint as this file lists them.
std::vector<int> joint_order(const Context& c, const YAML::Node& joints) {
  std::vector<int> order;
  if (!joints) {
    for (int k = 0; k < c.n(); ++k) order.push_back(k);
    return order;
  }
  c.in.require_sequence(joints, "`joints`");
  for (const auto& j : joints) {
    const std::string name = c.in.text(j);
    const int k = c.active_index(name);
    if (k < 0)
      throw c.in.error(j, "`joints` names " + name + ", which is not an active joint: " +
                              c.not_active_because(name) + "; the active joints are " + c.active_list());
    if (std::find(order.begin(), order.end(), k) != order.end())
      throw c.in.error(j, name + " is listed twice in `joints`");
    order.push_back(k);
  }
  if (static_cast<int>(order.size()) != c.n())
    throw c.in.error(joints, "`joints` must list every active joint of the model (" + c.active_list() +
                                 "): the rows of K_P, K_I and K_D are in this order");
  return order;
}

IntervalMatrixX read_matrix(Context& c, const YAML::Node& node, const std::string& name,
                            const std::vector<int>& order) {
  const int n = c.n();
  const std::string model_size =
      fmt::format(" (the model has {} active joints: {})", n, c.active_list());
  auto all = [&](bool (YAML::Node::*is)() const) {
    return std::all_of(node.begin(), node.end(), [&](const YAML::Node& x) { return (x.*is)(); });
  };
  IntervalMatrixX listed = IntervalMatrixX::Constant(n, n, Interval(0.0));  // in file order
  if (node.IsScalar()) {
    const Interval s = gain_number(c, node, name);
    for (int a = 0; a < n; ++a) listed(a, a) = s;
  } else if (node.IsSequence() && all(&YAML::Node::IsScalar)) {
    if (static_cast<int>(node.size()) != n)
      throw c.in.error(node, fmt::format("{} lists {} numbers for its diagonal{}", name, node.size(), model_size));
    for (int a = 0; a < n; ++a) listed(a, a) = gain_number(c, node[a], fmt::format("{}[{}]", name, a));
  } else if (node.IsSequence() && all(&YAML::Node::IsSequence)) {
    if (static_cast<int>(node.size()) != n)
      throw c.in.error(node, fmt::format("{} has {} rows{}", name, node.size(), model_size));
    std::vector<std::vector<Entry>> e(n);
    for (int a = 0; a < n; ++a) {
      const YAML::Node row = node[a];
      if (static_cast<int>(row.size()) != n)
        throw c.in.error(row, fmt::format("row {} of {} has {} entries{}", a, name, row.size(), model_size));
      for (int b = 0; b < n; ++b) e[a].push_back(read_entry(c, row[b], fmt::format("{}[{}][{}]", name, a, b)));
    }
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < a; ++b) {
        if (!same_number(e[a][b], e[b][a]))
          throw c.in.error(node[a][b], fmt::format("{} is not symmetric: {}[{}][{}] = {} but {}[{}][{}] = {}; the "
                                                   "theorem is about symmetric gains: make the two equal",
                                                   name, name, a, b, c.in.text(node[a][b]), name, b, a,
                                                   c.in.text(node[b][a])));
      }
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) listed(a, b) = e[a][b].value;
  } else {
    throw c.in.error(node, name + " must be a number (times the identity), a list of numbers (the diagonal) "
                                  "or a list of rows (a full symmetric matrix)" + model_size);
  }
  IntervalMatrixX m(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) m(order[a], order[b]) = listed(a, b);
  lint_definiteness(c, m, name, node, "");
  return m;
}

Gains read_fbverify(Context& c) {
  const YAML::Node& root = c.in.root();
  c.in.allow_keys(root, kFbverifyKeys);
  c.reject_duplicate_keys(root);
  Gains g;
  g.format = "fbverify";
  if (const YAML::Node a = root["alpha"]) {
    g.alpha = gain_number(c, a, "alpha");
    if (!certainly_gt(*g.alpha, Interval(1.0 / kMaxGainMagnitude)))
      throw c.in.error(a, fmt::format("alpha must be positive, and above {:g} (it weighs the cross term of the Lyapunov "
                                      "function, and K_I/alpha would overflow); leave it out to let fbverify search the "
                                      "valid range",
                                      1.0 / kMaxGainMagnitude));
  }
  if (const YAML::Node m = root["model"]) {
    const std::filesystem::path named = c.in.relative_path(m);
    std::error_code ignored;
    if (std::filesystem::weakly_canonical(named, ignored) !=
        std::filesystem::weakly_canonical(c.model.model_file, ignored))
      c.add(m, Severity::kNote,
            "this file names the model " + named.string() + ", but the gains are read for " +
                c.model.model_file.string() + ": the certificate is about the latter");
  }
  const std::vector<int> order = joint_order(c, root["joints"]);
  const auto matrices = matrices_of(g);
  for (std::size_t m = 0; m < matrices.size(); ++m)
    *matrices[m] = read_matrix(c, c.in.require(root, kMatrixNames[m]), kMatrixNames[m], order);
  return g;
}

// ---- ROS configurations -----------------------------------------------------------------

struct Dialect {
  const char* format;  // Gains::format
  bool ros2;
  // The controller types that run a joint-space position PID commanding joint torque.
  std::array<const char*, 2> position_pids;
  const char* how_to_add;  // {0}: the joint
};

constexpr Dialect kRos1{"ros1", false,
                        {"effort_controllers/JointPositionController", "effort_controllers/JointTrajectoryController"},
                        "add a controller `{{type: effort_controllers/JointPositionController, joint: {0}, "
                        "pid: {{p: ..., i: ..., d: ..., i_clamp: ...}}}}`"};
constexpr Dialect kRos2{"ros2", true,
                        {"joint_trajectory_controller/JointTrajectoryController", "pid_controller/PidController"},
                        "add `gains: {{{0}: {{p: ..., i: ..., d: ...}}}}` to the ros__parameters of an effort "
                        "controller"};

enum class Kind { kNumber, kBool, kText };

// The PID parameters control_toolbox reads. A modifier (effect set) changes the control law
// unless it has its neutral value; the theorem is about the plain PID.
struct PidParameter {
  const char* key;
  Kind kind;
  bool ros1, ros2;
  const char* effect = nullptr;
  double neutral_number = 0.0;
  const char* neutral_text = "";
};

constexpr PidParameter kPidParameters[] = {
    {"p", Kind::kNumber, true, true},
    {"i", Kind::kNumber, true, true},
    {"d", Kind::kNumber, true, true},
    {"i_clamp", Kind::kNumber, true, true},
    {"i_clamp_min", Kind::kNumber, true, true},
    {"i_clamp_max", Kind::kNumber, true, true},
    {"publish_state", Kind::kBool, true, false},
    {"tracking_time_constant", Kind::kNumber, false, true},
    {"ff_velocity_scale", Kind::kNumber, false, true},
    {"feedforward_gain", Kind::kNumber, false, true},
    {"antiwindup", Kind::kBool, true, true, "anti-windup alters the integral whenever a clamp binds"},
    {"antiwindup_strategy", Kind::kText, false, true, "anti-windup alters the integral whenever the output saturates",
     0.0, "none"},
    {"u_clamp_max", Kind::kNumber, false, true, "the PID output is clamped", kInf},
    {"u_clamp_min", Kind::kNumber, false, true, "the PID output is clamped", -kInf},
    {"saturation", Kind::kBool, false, true, "the PID output is clamped to [u_clamp_min, u_clamp_max]"},
    {"error_deadband", Kind::kNumber, false, true, "integration stops while the error is inside the deadband"},
    {"angle_wraparound", Kind::kBool, false, true, "the position error is wrapped into [-pi, pi]"},
    {"normalize_error", Kind::kBool, false, true, "the position error is wrapped into [-pi, pi]"},
};

const PidParameter* pid_parameter(const Dialect& d, const std::string& key) {
  for (const auto& p : kPidParameters)
    if (key == p.key && (d.ros2 ? p.ros2 : p.ros1)) return &p;
  return nullptr;
}

// Its YAML::Node members are bound once: assigning to a bound Node would overwrite the
// document's node it refers to (yaml-cpp's reference semantics).
struct RosController {
  std::string name;      // as written, with the namespaces above it
  YAML::Node key;        // where the name is written
  YAML::Node params;     // ROS 1: the controller's map; ROS 2: its ros__parameters
  std::string type;      // empty when this file does not say
  YAML::Node type_node;
  std::vector<std::string> commands;  // ROS 2 command interfaces, empty when not stated
  YAML::Node commands_node;
};

RosController controller(std::string name, const YAML::Node& key, const YAML::Node& params) {
  RosController c;
  c.name = std::move(name);
  c.key = key;
  c.params = params;
  return c;
}

struct RosFile {
  std::vector<RosController> ros1, ros2;
  std::map<std::string, std::pair<std::string, YAML::Node>> ros2_types;  // from controller_manager
  std::size_t mappings = 0;  // visited by collect
};

// A YAML alias is a second path to the same mapping, and collect follows every path: ten levels
// of ten aliases each are 10^10 visits. A controller configuration has a few hundred mappings.
constexpr std::size_t kMaxRosMappings = 100000;

// The controller manager's `NAME: {type: ...}` entries.
void collect_declared_types(const Context& c, const YAML::Node& manager, RosFile& f) {
  c.reject_duplicate_keys(manager);
  for (const auto& kv : manager)
    if (kv.second.IsMap())
      if (const YAML::Node type = kv.second["type"]) f.ros2_types.emplace(c.in.key(kv.first), std::pair{c.in.text(type), type});
}

// Controllers are found by structure, under any namespaces: a map with `ros__parameters:` is a
// ROS 2 node (`controller_manager` declares the types), a map with `type:`, `joint:` or `joints:`
// a ROS 1 controller, and a `gains:` block the ROS 2 parameters of a controller without its node.
void collect(const Context& c, const YAML::Node& map, const std::string& prefix, RosFile& f) {
  if (++f.mappings > kMaxRosMappings)
    throw c.in.error(map, fmt::format("more than {} mappings to search for controllers (YAML aliases count each time "
                                      "they are used): this is not a controller configuration",
                                      kMaxRosMappings));
  c.reject_duplicate_keys(map);
  for (const auto& kv : map) {
    const std::string key = c.in.key(kv.first);
    const YAML::Node& v = kv.second;
    if (key == "gains") {
      f.ros2.push_back(controller(prefix + key, kv.first, map));
    } else if (!v.IsMap()) {
      continue;
    } else if (const YAML::Node p = v["ros__parameters"]) {
      c.in.require_map(p, "ros__parameters");
      if (key.ends_with("controller_manager"))
        collect_declared_types(c, p, f);
      else
        f.ros2.push_back(controller(prefix + key, kv.first, p));
    } else if (v["type"] || v["joint"] || v["joints"]) {
      RosController& ctl = f.ros1.emplace_back(controller(prefix + key, kv.first, v));
      if (const YAML::Node type = v["type"]) {
        ctl.type = c.in.text(type);
        ctl.type_node = type;
      }
    } else {
      collect(c, v, prefix + key + "/", f);
    }
  }
}

// One joint's PID gains as a controller gives them.
struct JointGains {
  const RosController* controller;
  std::string joint;
  YAML::Node where;  // where the joint is named
  YAML::Node pid;    // null when the controller gives none for this joint
};

void ros1_entries(const Context& c, const RosController& ctl, std::vector<JointGains>& out) {
  const YAML::Node& m = ctl.params;
  c.reject_duplicate_keys(m);
  if (const YAML::Node j = m["joint"]) {
    if (m["pid"] && m["gains"])
      throw c.in.error(m["gains"], "controller `" + ctl.name +
                                       "` has both `pid:` and `gains:`: keep the one it reads "
                                       "(effort_controllers/JointPositionController reads `pid:`)");
    out.push_back({&ctl, c.in.text(j), j, m["pid"] ? m["pid"] : m["gains"]});
  } else if (const YAML::Node joints = m["joints"]) {
    c.in.require_sequence(joints, "`joints`");
    const YAML::Node gains = m["gains"];
    if (gains) {
      c.in.require_map(gains, "`gains`");
      c.reject_duplicate_keys(gains);
    }
    for (const auto& j : joints) {
      const std::string name = c.in.text(j);
      out.push_back({&ctl, name, j, gains ? gains[name] : YAML::Node()});
    }
  }
}

void ros2_entries(const Context& c, const RosController& ctl, std::vector<JointGains>& out) {
  const YAML::Node gains = ctl.params["gains"];
  if (!gains) return;  // broadcasters, forward-command controllers: no PID
  c.in.require_map(gains, "`gains`");
  c.reject_duplicate_keys(gains);
  for (const auto& kv : gains) out.push_back({&ctl, c.in.key(kv.first), kv.first, kv.second});
}

void resolve_ros2_controller(const Context& c, const RosFile& f, RosController& ctl) {
  const auto declared = f.ros2_types.find(ctl.name.substr(ctl.name.find_last_of('/') + 1));
  if (declared != f.ros2_types.end()) std::tie(ctl.type, ctl.type_node) = declared->second;
  if (const YAML::Node list = ctl.params["command_interfaces"]) {  // joint_trajectory_controller
    c.in.require_sequence(list, "`command_interfaces`");
    for (const auto& x : list) ctl.commands.push_back(c.in.text(x));
    ctl.commands_node = list;
  } else if (const YAML::Node one = ctl.params["command_interface"]) {  // pid_controller
    ctl.commands.push_back(c.in.text(one));
    ctl.commands_node = one;
  }
}

// Refuses a controller of an active joint that is not a position PID commanding torque:
// certifying its gains as one would certify a controller that does not run.
void check_controller_type(Context& c, const Dialect& d, const RosController& ctl, const std::string& joint) {
  auto refuse = [&](const YAML::Node& at, const std::string& what) {
    return c.in.error(at, fmt::format("controller `{}` drives active joint {} {}: fbverify certifies a joint-space "
                                      "position PID that commands joint torque ({} or {}), and certifying these "
                                      "gains as one would be wrong; lock {} in the model, or configure such a PID "
                                      "for it",
                                      ctl.name, joint, what, d.position_pids[0], d.position_pids[1], joint));
  };
  const bool position_pid = std::find(d.position_pids.begin(), d.position_pids.end(), ctl.type) != d.position_pids.end();
  if (!d.ros2 && ctl.type.empty())
    throw refuse(ctl.key, "but has no `type:` (ros_control cannot load it either)");
  if (!ctl.type.empty() && !position_pid) throw refuse(ctl.type_node, "but is a " + ctl.type);
  if (!d.ros2) return;
  if (!ctl.commands.empty() && ctl.commands != std::vector<std::string>{"effort"})
    throw refuse(ctl.commands_node, "but commands `" + fmt::format("{}", fmt::join(ctl.commands, ", ")) +
                                 "`, so its PID output is not a joint torque");
  if (ctl.type.empty() || ctl.commands.empty())
    c.add(ctl.key, Severity::kNote,
          "this file does not say " +
              std::string(ctl.type.empty() ? "which controller type `" + ctl.name + "` is" : "") +
              (ctl.type.empty() && ctl.commands.empty() ? " nor " : "") +
              (ctl.commands.empty() ? "what `" + ctl.name + "` commands" : "") +
              ": fbverify takes its gains as a joint-space position PID commanding effort "
              "(joint_trajectory_controller/JointTrajectoryController with `command_interfaces: [effort]`); "
              "check that this is what runs");
}

// PyYAML (YAML 1.1), which loads ROS 1 parameters, reads "1e5", "1.0e5" and "-.5" as strings
// (a float needs a digit before the dot, or a dot alone, and a signed exponent) and "010" as
// octal 8: the controller would not get the number written. What it reads as a number is
//   [-+]?(0|[1-9][0-9]*) | [-+]?[0-9]+\.[0-9]*([eE][-+][0-9]+)? | \.[0-9]+([eE][-+][0-9]+)?
// matched by hand: libstdc++'s std::regex recurses once per character, and a 5 MB decimal
// overflowed the stack.
bool ros1_reads_as_written(std::string_view s) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - from;
  };
  const bool sign = !s.empty() && (s[0] == '+' || s[0] == '-');
  i = sign;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (sign || digits() == 0) return false;
  } else {
    const std::size_t first = i, n = digits();
    if (n == 0) return false;
    if (i == s.size()) return n == 1 || s[first] != '0';  // an integer; a leading 0 is octal
    if (s[i] != '.') return false;
    ++i;
    digits();
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i == s.size() || (s[i] != '+' && s[i] != '-')) return false;
    ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

// A number as ROS reads it: a plain (unquoted) YAML decimal, or for clamps also +-.inf. Text ROS
// would read as a string is refused: the controller would fail to start, or (for `i`, `d`)
// silently use 0.
Interval ros_number(const Context& c, const Dialect& d, const YAML::Node& node, const std::string& key, bool clamp) {
  const std::string t = c.in.text(node);
  if (node.Tag() == "!")
    throw c.in.error(node, fmt::format("`{}: \"{}\"` is quoted: ROS reads a string, not a number; remove the quotes",
                                       key, t));
  if (clamp) {
    const std::string magnitude = t.substr(!t.empty() && (t[0] == '+' || t[0] == '-'));
    if (magnitude == ".inf" || magnitude == ".Inf" || magnitude == ".INF") return Interval(t[0] == '-' ? -kInf : kInf);
  }
  Interval value;
  try {
    value = Interval::from_decimal(t);
  } catch (const std::invalid_argument&) {
    throw c.in.error(node, fmt::format("`{}` must be a finite decimal number, not '{}'", key, t));
  }
  if (!d.ros2 && !ros1_reads_as_written(t))
    throw c.in.error(node, fmt::format("ROS 1 (PyYAML, YAML 1.1) does not read `{}: {}` as that number: a float needs "
                                       "digits, a dot and a signed exponent (1.0e+5), and a leading 0 makes an "
                                       "integer octal; write it as a plain decimal",
                                       key, t));
  return value;
}

bool is_integer_literal(const YAML::Node& node) {
  if (!node.IsScalar() || node.Tag() != "?") return false;
  const std::string& t = node.Scalar();
  const std::size_t first = !t.empty() && (t[0] == '+' || t[0] == '-');
  return t.size() > first && std::all_of(t.begin() + first, t.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
}

bool is_neutral(const Context& c, const Dialect& d, const YAML::Node& node, const PidParameter& p) {
  switch (p.kind) {
    case Kind::kNumber:
      return ros_number(c, d, node, p.key, true) == Interval(p.neutral_number);
    case Kind::kText:
      return c.in.text(node) == p.neutral_text;
    case Kind::kBool:
      try {
        return !node.as<bool>();
      } catch (const YAML::Exception&) {
        throw c.in.error(node, fmt::format("`{}` must be true or false", p.key));
      }
  }
  return false;
}

// The bounds control_toolbox clamps the integral term to; nullopt when the file leaves them to
// a default that depends on the ROS 2 release.
std::optional<std::pair<Interval, Interval>> integral_clamp(const Context& c, const Dialect& d, const YAML::Node& pid) {
  const YAML::Node both = pid["i_clamp"], lo = pid["i_clamp_min"], hi = pid["i_clamp_max"];
  auto value = [&](const YAML::Node& n, const char* key) { return ros_number(c, d, n, key, true); };
  if (d.ros2) {
    // Humble and Iron read only the symmetric `i_clamp` (default 0); later releases only
    // `i_clamp_min`/`i_clamp_max` (defaults -inf, inf).
    if (both) return std::pair{-abs(value(both, "i_clamp")), abs(value(both, "i_clamp"))};
    if (!lo && !hi) return std::nullopt;
    return std::pair{lo ? value(lo, "i_clamp_min") : Interval(-kInf), hi ? value(hi, "i_clamp_max") : Interval(kInf)};
  }
  // ROS 1: `i_clamp` (default 0) sets both bounds, `i_clamp_min`/`i_clamp_max` override one;
  // magnitudes are taken, so the lower bound is <= 0 <= the upper one.
  const Interval c0 = both ? abs(value(both, "i_clamp")) : Interval(0.0);
  return std::pair{lo ? -abs(value(lo, "i_clamp_min")) : -c0, hi ? abs(value(hi, "i_clamp_max")) : c0};
}

// What the verdict is about when the integral term is clamped to 0: the PD that runs, or (with
// --assume-integral) the PID that `i:` describes.
std::string integral_off_consequence(const GainsOptions& o, const std::string& joint) {
  return o.assume_integral ? "; --assume-integral: the verdict is on the PID of `i:` as if it were not clamped"
                           : "; the verdict is on that controller (K_I = 0 for " + joint +
                                 ", which (45) excludes); --assume-integral gives the verdict on the PID of `i:` instead";
}

// Lints the clamp of one joint's integral term; true when it is clamped to 0 (or may be: ROS 2
// releases disagree on the default), so that the joint runs a PD.
bool lint_integral_clamp(Context& c, const Dialect& d, const JointGains& e, const Interval& i, const GainsOptions& o) {
  if (i == Interval(0.0)) return false;  // no integral action to lose
  const YAML::Node at = e.pid["i"];
  const auto clamp = integral_clamp(c, d, e.pid);
  if (!clamp) {
    c.add(at, Severity::kWarning,
          "no integral clamp is given for " + e.joint +
              ": on ROS 2 Humble and Iron (`i_clamp`, default 0.0) the integral term is clamped to 0, so " +
              e.joint + " runs a PD, not the PID; later releases (`i_clamp_min`/`i_clamp_max`, default "
              "-inf/inf) leave it unclamped. State the clamp for the release that runs" +
              integral_off_consequence(o, e.joint));
    return true;
  }
  const auto& [lo, hi] = *clamp;
  const std::string bounds = "[" + show(lo) + ", " + show(hi) + "]";
  const bool none_given = !e.pid["i_clamp"] && !e.pid["i_clamp_min"] && !e.pid["i_clamp_max"];
  const std::string fix = "; set `i_clamp` (or `i_clamp_min` and `i_clamp_max`) to the largest integral torque allowed";
  if (hi.upper() <= 0.0 && lo.lower() >= 0.0) {
    c.add(at, Severity::kWarning,
          "the integral term of " + e.joint + " is clamped to [0, 0]" +
              (none_given ? " (`i_clamp` is not set and control_toolbox defaults it to 0)" : "") +
              ": integral action is off and " + e.joint + " runs a PD, not the PID" + fix +
              integral_off_consequence(o, e.joint));
    return true;
  }
  if (hi.upper() <= 0.0 || lo.lower() >= 0.0) {
    c.add(at, Severity::kWarning,
          "the integral term of " + e.joint + " is clamped to " + bounds +
              ": it can push one way only, so " + e.joint + " does not run the certified PID" + fix);
  } else if (lo.is_finite() || hi.is_finite()) {
    c.add(at, Severity::kNote,
          "the integral term of " + e.joint + " is clamped to " + bounds +
              ": a saturation the theorem does not model; the certificate describes this controller only while "
              "the integral torque stays inside");
  }
  return false;
}

struct JointPid {
  std::array<Interval, 3> gain;   // p, i, d
  std::array<YAML::Node, 3> at;   // where each is written (the PID map when it is not)
};

JointPid read_pid(Context& c, const Dialect& d, const JointGains& e, const GainsOptions& o, bool& integral_off) {
  if (!e.pid || e.pid.IsNull())
    throw c.in.error(e.where, fmt::format("controller `{}` gives no PID gains for {}: {}", e.controller->name,
                                          e.joint, fmt::format(fmt::runtime(d.how_to_add), e.joint)));
  c.in.require_map(e.pid, "the PID gains of " + e.joint);
  c.reject_duplicate_keys(e.pid);
  for (const auto& kv : e.pid) {
    const std::string key = c.in.key(kv.first);
    const PidParameter* p = pid_parameter(d, key);
    if (!p) {
      c.add(kv.first, Severity::kWarning,
            "`" + key + "` is not a PID parameter control_toolbox reads here: it has no effect (misspelt?)");
      continue;
    }
    if (d.ros2 && p->kind == Kind::kNumber && is_integer_literal(kv.second))
      c.add(kv.second, Severity::kWarning,
            fmt::format("`{0}: {1}` is an integer literal: ROS 2 declares `{0}` as a double and refuses an "
                        "integer when the controller loads (parameter type mismatch); write `{1}.0`",
                        key, kv.second.Scalar()));
    if (p->effect && !is_neutral(c, d, kv.second, *p))
      c.add(kv.first, Severity::kNote,
            fmt::format("`{}: {}`: {}, which the theorem does not model (it is about the plain PID); the "
                        "certificate describes {} only where this does not act",
                        key, kv.second.Scalar(), p->effect, e.joint));
  }
  JointPid r;
  for (std::size_t g = 0; g < kPidKeys.size(); ++g) {
    const YAML::Node v = e.pid[kPidKeys[g]];
    r.at[g] = v ? v : e.pid;
    if (v) {
      r.gain[g] = physical_gain(c, v, ros_number(c, d, v, kPidKeys[g], false), kPidKeys[g]);
    } else if (!d.ros2 && g == 0) {
      throw c.in.error(e.pid, "no `p:` for " + e.joint + ": control_toolbox refuses to start a PID without it");
    } else {
      r.gain[g] = Interval(0.0);
      c.add(e.pid, Severity::kWarning, fmt::format("no `{}:` for {}: ROS uses 0", kPidKeys[g], e.joint));
    }
  }
  integral_off = lint_integral_clamp(c, d, e, r.gain[1], o);
  return r;
}

Gains read_ros(Context& c, const GainsOptions& o) {
  RosFile f;
  collect(c, c.in.root(), "", f);
  if (!f.ros1.empty() && (!f.ros2.empty() || !f.ros2_types.empty()))
    throw c.in.error(f.ros1.front().key, "this file mixes ROS 1 controllers (`" + f.ros1.front().name +
                                             "`) with ROS 2 parameters: give one configuration");
  const bool ros2 = !f.ros2.empty() || !f.ros2_types.empty();
  if (!ros2 && f.ros1.empty())
    throw c.in.error(c.in.root(),
                     "not a gains file: expected fbverify gains (`K_P:`, `K_I:`, `K_D:`), ROS 1 controllers "
                     "(`NAME: {type: ..., joint: ..., pid: {p, i, d}}`) or ROS 2 parameters "
                     "(`NAME: {ros__parameters: {gains: {JOINT: {p, i, d}}}}`)");
  const Dialect& d = ros2 ? kRos2 : kRos1;
  std::vector<JointGains> entries;
  for (auto& ctl : ros2 ? f.ros2 : f.ros1) {
    if (ros2) {
      resolve_ros2_controller(c, f, ctl);
      ros2_entries(c, ctl, entries);
    } else {
      ros1_entries(c, ctl, entries);
    }
  }

  std::vector<const JointGains*> of_joint(c.n(), nullptr);
  for (const auto& e : entries) {
    const int k = c.active_index(e.joint);
    if (k < 0) {
      c.add(e.where, Severity::kNote, "controller `" + e.controller->name + "` is ignored: " + c.not_active_because(e.joint));
    } else if (const JointGains* first = of_joint[k]) {
      throw c.in.error(e.where, fmt::format("{} has gains twice: in `{}` (line {}) and in `{}`; ROS runs whichever "
                                            "is started: keep one",
                                            e.joint, first->controller->name, c.in.location(first->where).line,
                                            e.controller->name));
    } else {
      of_joint[k] = &e;
    }
  }
  std::set<const RosController*> checked;
  for (int k = 0; k < c.n(); ++k) {
    const std::string& joint = c.model.coordinates[c.model.n_passive + k].name;
    if (!of_joint[k])
      throw InputError({c.in.file().string(), 0, 0, ""},
                       fmt::format("no gains for active joint {} of model {} ({}): {}", joint, c.model.name,
                                   c.model.model_file.string(), fmt::format(fmt::runtime(d.how_to_add), joint)));
    if (checked.insert(of_joint[k]->controller).second) check_controller_type(c, d, *of_joint[k]->controller, joint);
  }

  Gains g;
  g.format = d.format;
  const auto matrices = matrices_of(g);
  for (auto* m : matrices) *m = IntervalMatrixX::Constant(c.n(), c.n(), Interval(0.0));
  std::vector<JointPid> pids;
  for (int k = 0; k < c.n(); ++k) {
    bool integral_off = false;
    pids.push_back(read_pid(c, d, *of_joint[k], o, integral_off));
    // The controller that runs: no integral action where it is clamped to 0.
    if (integral_off && !o.assume_integral) {
      pids[k].gain[1] = Interval(0.0);
      g.integral_off.push_back(of_joint[k]->joint);
    }
    for (std::size_t m = 0; m < matrices.size(); ++m) (*matrices[m])(k, k) = pids[k].gain[m];
  }
  for (std::size_t m = 0; m < matrices.size(); ++m) {
    if (m == 1 && !g.integral_off.empty()) continue;  // the clamp's finding says why K_I is 0
    int weakest = 0;  // the diagonal entry to blame if the matrix is not positive definite
    for (int k = 1; k < c.n(); ++k)
      if (pids[k].gain[m].lower() < pids[weakest].gain[m].lower()) weakest = k;
    lint_definiteness(c, *matrices[m], kMatrixNames[m], pids[weakest].at[m],
                      fmt::format(" ({} = {} for {})", kPidKeys[m], show(pids[weakest].gain[m]),
                                  of_joint[weakest]->joint));
  }
  return g;
}

}  // namespace

std::optional<std::filesystem::path> model_path_of_gains(const std::filesystem::path& gains_file) {
  const YamlInput in(gains_file);
  in.require_map(in.root(), "a gains file");
  const YAML::Node m = in.root()["model"];
  if (!m) return std::nullopt;
  return in.relative_path(m);
}

Gains load_gains(const std::filesystem::path& gains_file, const RobotModel& model, const GainsOptions& options) {
  RoundingScope rounding;
  Context c(gains_file, model);
  c.in.require_map(c.in.root(), "a gains file");
  Gains g = is_fbverify_file(c.in.root()) ? read_fbverify(c) : read_ros(c, options);
  g.assume_integral = options.assume_integral;
  g.file = gains_file;
  g.lint = std::move(c.lint);
  return g;
}

}  // namespace fbv
