// fbverify eval MODEL: H, raw g, dg/dx, C(x,xd)xd, K_s, B_s at a point, or their interval
// enclosures over a box (--box).
#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cfenv>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/problems/constants_json.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/robot_quantities.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"

namespace fbv::cli {
namespace {

struct EvalArgs {
  std::string model, state, velocity, box, payload;
  bool json = false;
};

// "name=value,name=value" (or name=lo:hi for boxes) -> (name, text) pairs, names checked.
std::vector<std::pair<int, std::string>> parse_assignments(const RobotModel& m, const std::string& text,
                                                           const std::string& option) {
  std::vector<std::pair<int, std::string>> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError({option}, "'" + item + "' is not name=value: write e.g. " + option + " " + m.coordinates[0].name + "=0.1");
    const std::string name = item.substr(0, eq);
    const int i = m.coordinate_index(name);
    if (i < 0) {
      std::string known;
      for (const auto& c : m.coordinates) known += " " + c.name;
      throw InputError({option}, "unknown coordinate '" + name + "' (coordinates:" + known + ")");
    }
    out.emplace_back(i, item.substr(eq + 1));
  }
  return out;
}

Interval parse_number(const std::string& text, const std::string& option) {
  try {
    return Interval::from_decimal(text);
  } catch (const std::invalid_argument& e) {
    throw InputError({option}, std::string(e.what()) + ": give a finite decimal number");
  }
}

template <class S>
nlohmann::json to_json(const S& x) {
  if constexpr (std::is_same_v<S, double>)
    return x;
  else
    return interval_json(x);
}

template <class S>
nlohmann::json matrix_json(const MatrixX<S>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(to_json(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

template <class S>
nlohmann::json vector_json(const VectorX<S>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(to_json(v[i]));
  return a;
}

template <class S, class M>
nlohmann::json evaluate_all(const RobotModel& robot, const ModelTpl<M>& rigid, const VectorX<S>& x, const VectorX<S>& xd) {
  nlohmann::json j;
  j["coordinates"] = nlohmann::json::array();
  for (const auto& c : robot.coordinates) j["coordinates"].push_back(c.name);
  DataTpl<S> data(rigid);
  j["H"] = matrix_json<S>(mass_matrix(rigid, data, x));
  j["g"] = vector_json<S>(gravity_vector(rigid, data, x));
  j["dg_dx"] = matrix_json<S>(gravity_jacobian(rigid, x));
  j["Cqd"] = vector_json<S>(coriolis_times_velocity(rigid, data, x, xd));
  const VectorX<S> xp = x.head(robot.n_passive);
  if (robot.n_passive > 0) {
    j["K_s"] = matrix_json<S>(suspension_stiffness<S>(robot, xp));
    j["B_s"] = matrix_json<S>(suspension_damping<S>(robot, xp));
  } else {
    j["K_s"] = j["B_s"] = nlohmann::json::array();
  }
  return j;
}

// inf or nan in H, g, ... is no value to print: the model's numbers or the state overflowed (a
// mass of 1e308, a velocity of 1e300), or a suspension expression left its domain there. At a
// point the values are doubles computed rounding upward, where an overflow towards -inf stops at
// -DBL_MAX: `overflowed` (the FP overflow or invalid flag) tells it where the value cannot.
void require_finite(const nlohmann::json& j, const RobotModel& robot, bool overflowed) {
  const std::function<bool(const nlohmann::json&)> finite = [&](const nlohmann::json& v) {
    return v.is_number() ? std::isfinite(v.get<double>()) : std::all_of(v.begin(), v.end(), finite);  // arrays
  };
  const auto refuse = [&](const std::string& what) {
    return InputError({robot.model_file.string()},
                      fmt::format("{} is not finite here: the model's numbers (masses, inertias, lengths, gravity) or "
                                  "the --state, --velocity or --box given overflow double arithmetic, or a suspension "
                                  "expression is undefined there",
                                  what));
  };
  for (const char* key : {"H", "g", "dg_dx", "Cqd", "K_s", "B_s"})
    if (!finite(j[key])) throw refuse(key);
  if (overflowed) throw refuse("a value");
}

std::string format_value(const nlohmann::json& v) {
  if (v.is_array()) return fmt::format("[{:.10g}, {:.10g}]", v[0].get<double>(), v[1].get<double>());
  return fmt::format("{:.10g}", v.get<double>());
}

// Each matrix and vector in columns as wide as its widest entry (an enclosure "[lo, hi]" is
// often wider than any fixed width), two spaces apart, right-aligned.
void print_human(const nlohmann::json& j) {
  std::cout << "coordinates:";
  for (const auto& c : j["coordinates"]) std::cout << " " << c.get<std::string>();
  std::cout << "\n";
  for (const char* key : {"H", "g", "dg_dx", "Cqd", "K_s", "B_s"}) {
    const bool matrix = std::string(key) != "g" && std::string(key) != "Cqd";
    const nlohmann::json rows = matrix ? j[key] : nlohmann::json::array({j[key]});
    std::size_t width = 0;
    for (const auto& row : rows)
      for (const auto& e : row) width = std::max(width, format_value(e).size());
    std::cout << key << ":\n";
    for (const auto& row : rows) {
      for (const auto& e : row) std::cout << fmt::format("  {:>{}}", format_value(e), width);
      std::cout << "\n";
    }
  }
}

// --payload candidate=N (a witness's recorded payload) or mass=M,com_x=X,com_y=Y,com_z=Z (unnamed:
// the range's lower end; inertia: the given tensor, or none for a payload bounded by a radius).
PayloadPoint payload_point(const RobotModel& robot, const std::string& text) {
  if (!robot.payload) throw InputError({"--payload"}, "the model has no `payload:` block");
  const Payload& p = *robot.payload;
  const auto candidates = payload_candidates(p);
  PayloadPoint point{p.mass.low, Vector3<Interval>(p.com[0].low, p.com[1].low, p.com[2].low),
                     p.tensor ? *p.tensor : Matrix3<Interval>::Zero()};
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    const auto admissible = [&](const DecimalRange& range, const Interval& x) {
      if (x.lower() < range.hull().lower() || x.upper() > range.hull().upper())
        throw InputError({"--payload"}, name + "=" + value + " is outside the model's payload range");
      return x;
    };
    if (name == "candidate") {
      const Interval k = parse_number(value, "--payload");
      if (!k.is_point() || k.lower() < 0 || k.lower() >= static_cast<double>(candidates.size()) || k.lower() != std::floor(k.lower()))
        throw InputError({"--payload"}, "candidate=" + value + ": give an index 0.." + std::to_string(candidates.size() - 1));
      return candidates[static_cast<std::size_t>(k.lower())];
    } else if (name == "mass") {
      point.mass = admissible(p.mass, parse_number(value, "--payload"));
    } else if (name == "com_x" || name == "com_y" || name == "com_z") {
      const int k = name.back() - 'x';
      point.com[k] = admissible(p.com[k], parse_number(value, "--payload"));
    } else {
      throw InputError({"--payload"}, "'" + item + "': write candidate=N or mass=M,com_x=X,com_y=Y,com_z=Z");
    }
  }
  return point;
}

int eval(const EvalArgs& a) {
  const RobotModel loaded = load_model(a.model);
  const RobotModel robot = a.payload.empty() ? loaded : at_payload(loaded, payload_point(loaded, a.payload));
  const int n = robot.nq();
  RoundingScope rounding;
  nlohmann::json j;
  bool overflowed = false;
  if (!a.box.empty()) {
    if (!a.state.empty()) throw InputError({"--box"}, "give either --state or --box, not both");
    VectorX<Interval> x(n), xd(n);
    for (int i = 0; i < n; ++i) x[i] = robot.coordinates[i].range, xd[i] = Interval(0.0);
    for (const auto& [i, text] : parse_assignments(robot, a.box, "--box")) {
      const auto colon = text.find(':');
      if (colon == std::string::npos) throw InputError({"--box"}, "'" + text + "' is not lo:hi");
      const Interval lo = parse_number(text.substr(0, colon), "--box"), hi = parse_number(text.substr(colon + 1), "--box");
      if (lo.lower() > hi.upper()) throw InputError({"--box"}, "lo > hi for " + robot.coordinates[i].name);
      x[i] = Interval(lo.lower(), hi.upper());
    }
    if (!a.velocity.empty())
      for (const auto& [i, text] : parse_assignments(robot, a.velocity, "--velocity")) xd[i] = parse_number(text, "--velocity");
    j = evaluate_all<Interval>(robot, robot.rigid, x, xd);
    j["box"] = true;
  } else {
    VectorX<double> x = VectorX<double>::Zero(n), xd = VectorX<double>::Zero(n);
    for (const auto& [i, text] : parse_assignments(robot, a.state, "--state")) x[i] = parse_number(text, "--state").midpoint();
    if (!a.velocity.empty())
      for (const auto& [i, text] : parse_assignments(robot, a.velocity, "--velocity"))
        xd[i] = parse_number(text, "--velocity").midpoint();
    const ModelTpl<double> point = robot.rigid.cast<double>();
    std::feclearexcept(FE_OVERFLOW | FE_INVALID);
    j = evaluate_all<double>(robot, point, x, xd);
    overflowed = std::fetestexcept(FE_OVERFLOW | FE_INVALID);
  }
  require_finite(j, robot, overflowed);
  if (a.json) {
    j.erase("box");
    std::cout << j.dump(2) << "\n";
  } else {
    print_human(j);
  }
  return exit_code::kSuccess;
}

}  // namespace

void register_eval(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("eval", "evaluate H, g, dg/dx, C(x,xd)xd, K_s, B_s at a point or over a box");
  static EvalArgs args;
  cmd->add_option("model", args.model, "model file (YAML)")->required();
  cmd->add_option("--state", args.state, "name=value,... (unnamed coordinates: 0)");
  cmd->add_option("--velocity", args.velocity, "name=value,... (unnamed: 0)");
  cmd->add_option("--box", args.box, "name=lo:hi,... interval enclosures (unnamed: the domain)");
  cmd->add_option("--payload", args.payload,
                  "one admissible payload: candidate=N (as in a witness) or mass=M,com_x=X,com_y=Y,com_z=Z");
  cmd->add_flag("--json", args.json, "JSON output");
  cmd->callback([&runner] { runner = [] { return guarded([] { return eval(args); }); }; });
}

}  // namespace fbv::cli
