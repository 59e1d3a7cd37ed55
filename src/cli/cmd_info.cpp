// fbverify info MODEL [--json]: what fbverify understood of a model file, as text or as JSON
// for scripts (every number the enclosure the model holds, as [lower, upper]).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "fbv/problems/constants_json.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv::cli {
namespace {

std::string type_name(JointType t) { return t == JointType::kPrismatic ? "prismatic" : "revolute"; }

nlohmann::json vector_json(const Vector3<Interval>& v) {
  return nlohmann::json::array({interval_json(v[0]), interval_json(v[1]), interval_json(v[2])});
}

nlohmann::json tensor_json(const Matrix3<Interval>& t) {
  return {{"ixx", interval_json(t(0, 0))}, {"iyy", interval_json(t(1, 1))}, {"izz", interval_json(t(2, 2))},
          {"ixy", interval_json(t(0, 1))}, {"ixz", interval_json(t(0, 2))}, {"iyz", interval_json(t(1, 2))}};
}

// The keys mirror the text form's sections; docs/cli.md lists them.
nlohmann::json info_json(const RobotModel& m) {
  RoundingScope rounding;
  nlohmann::json j;
  j["name"] = m.name;
  j["model_file"] = m.model_file.string();
  j["urdf_file"] = m.urdf_file.string();
  j["coordinates"] = nlohmann::json::array();
  for (const auto& c : m.coordinates)
    j["coordinates"].push_back({{"name", c.name},
                                {"role", c.role == CoordinateRole::kPassive ? "passive" : "active"},
                                {"type", type_name(c.type)},
                                {"axis", {c.axis[0], c.axis[1], c.axis[2]}},
                                {"domain", interval_json(c.range)},
                                {"from", c.range_source}});
  j["locked"] = nlohmann::json::array();
  for (const auto& l : m.locked) j["locked"].push_back({{"name", l.name}, {"value", interval_json(l.value)}});
  j["link_masses"] = nlohmann::json::object();
  for (const auto& [name, mass] : m.link_masses) j["link_masses"][name] = interval_json(mass);
  j["base"] = m.base ? nlohmann::json{{"mass", interval_json(m.base->mass)},
                                      {"com", vector_json(centre_of_mass(*m.base))},
                                      {"inertia", tensor_json(rotational_about_com(*m.base))}}
                     : nlohmann::json();
  j["mount"] = m.mount ? nlohmann::json{{"xyz", vector_json(m.mount->xyz)}, {"rpy", vector_json(m.mount->rpy)}}
                       : nlohmann::json();
  j["payload"] = m.payload ? nlohmann::json{{"link", m.payload->link},
                                            {"mass", interval_json(m.payload->mass.hull())},
                                            {"com", nlohmann::json::array({interval_json(m.payload->com[0].hull()),
                                                                           interval_json(m.payload->com[1].hull()),
                                                                           interval_json(m.payload->com[2].hull())})}}
                           : nlohmann::json();
  j["total_mass"] = interval_json(m.total_mass);
  j["gravity"] = vector_json(m.rigid.gravity);
  j["preload"] = nlohmann::json::array();
  for (std::size_t k = 0; k < m.weight_cancelled.size(); ++k)
    j["preload"].push_back({{"coordinate", m.coordinates[m.weight_cancelled[k]].name},
                            {"cancelled_weight", interval_json(m.cancelled_weight[k])}});
  j["parameters"] = nlohmann::json::object();
  for (const auto& [name, v] : m.parameters) j["parameters"][name] = interval_json(v);
  j["suspension"] = m.suspension.n > 0 ? nlohmann::json{{"n", m.suspension.n}, {"file", m.suspension.file.string()}}
                                       : nlohmann::json();
  j["warnings"] = nlohmann::json::array();
  for (const auto& w : m.warnings) j["warnings"].push_back(w.text());
  return j;
}

int info(const std::string& path, bool json) {
  const RobotModel m = load_model(path);
  if (json) {
    std::cout << info_json(m).dump(2) << "\n";
    return exit_code::kSuccess;
  }
  std::cout << fmt::format("model {}  ({}; URDF {})\n", m.name, m.model_file.string(), m.urdf_file.string());
  std::cout << fmt::format("\n{:<12} {:<8} {:<10} {:<22} {:<26} {}\n", "coordinate", "role", "type", "axis",
                           "domain", "from");
  for (const auto& c : m.coordinates)
    std::cout << fmt::format("{:<12} {:<8} {:<10} {:<22} {:<26} {}\n", c.name,
                             c.role == CoordinateRole::kPassive ? "passive" : "active", type_name(c.type),
                             fmt::format("[{:g}, {:g}, {:g}]", c.axis[0], c.axis[1], c.axis[2]),
                             fmt::format("[{:.8g}, {:.8g}]", c.range.lower(), c.range.upper()), c.range_source);
  for (const auto& l : m.locked)
    std::cout << fmt::format("{:<12} {:<8} at {:.12g}\n", l.name, "locked", l.value.midpoint());
  std::cout << "\nlink masses (kg, after merging fixed and locked links):\n";
  for (const auto& [name, mass] : m.link_masses) std::cout << fmt::format("  {:<16} {:.12g}\n", name, mass.midpoint());
  if (m.payload) {
    const Payload& p = *m.payload;
    auto range = [](const DecimalRange& r) { return fmt::format("[{:.6g}, {:.6g}]", r.hull().lower(), r.hull().upper()); };
    std::cout << fmt::format("  {:<16} {} at {}, COM in {} x {} x {} m, inertia about its COM: {}\n", "payload", range(p.mass),
                             p.link, range(p.com[0]), range(p.com[1]), range(p.com[2]),
                             p.tensor ? std::string("the given tensor")
                                      : fmt::format("principal moments in [0, m * {:.6g}^2]", p.radius.midpoint()));
  }
  if (m.base) {
    // As `base:` reads it back from the merged body: what the dynamics use, not the text.
    RoundingScope rounding;
    const Eigen::Vector3d c = centre_of_mass(*m.base).unaryExpr([](const Interval& x) { return x.midpoint(); });
    Eigen::Matrix3d i = rotational_about_com(*m.base).unaryExpr([](const Interval& x) { return x.midpoint(); });
    // Reading back leaves round-off where the file has 0 (1e-17 beside 2.1): shown as the 0 it is.
    const double scale = i.cwiseAbs().maxCoeff();
    i = i.unaryExpr([scale](double x) { return std::fabs(x) <= 1e-12 * scale ? 0.0 : x; });
    std::cout << fmt::format("  {:<16} {:.12g} (model file `base:`, moved by the passive joints about its frame's origin; "
                             "COM [{:.6g}, {:.6g}, {:.6g}] m, inertia about the COM ixx {:.6g} iyy {:.6g} izz {:.6g} "
                             "ixy {:.6g} ixz {:.6g} iyz {:.6g} kg m^2)\n",
                             "(base)", m.base->mass.midpoint(), c[0], c[1], c[2], i(0, 0), i(1, 1), i(2, 2), i(0, 1),
                             i(0, 2), i(1, 2));
  }
  std::cout << fmt::format("  {:<16} {:.12g}{}\n", "total", m.total_mass.midpoint(), m.payload ? " (payload at its midpoint)" : "");
  if (m.mount)
    std::cout << fmt::format("mount: the URDF root link at xyz [{:.8g}, {:.8g}, {:.8g}] m, rpy [{:.8g}, {:.8g}, {:.8g}] rad "
                             "in the base frame\n",
                             m.mount->xyz[0].midpoint(), m.mount->xyz[1].midpoint(),
                             m.mount->xyz[2].midpoint(), m.mount->rpy[0].midpoint(), m.mount->rpy[1].midpoint(),
                             m.mount->rpy[2].midpoint());
  std::cout << fmt::format("gravity: [{:g}, {:g}, {:g}] m/s^2\n", m.rigid.gravity[0].midpoint(),
                           m.rigid.gravity[1].midpoint(), m.rigid.gravity[2].midpoint());
  std::cout << "preload: ";
  if (m.weight_cancelled.empty()) std::cout << "none";
  for (std::size_t k = 0; k < m.weight_cancelled.size(); ++k)
    std::cout << fmt::format("{}cancels the weight term {:.10g} N along {}", k ? "; " : "",
                             m.cancelled_weight[k].midpoint(), m.coordinates[m.weight_cancelled[k]].name);
  std::cout << "\n";
  if (!m.parameters.empty()) {
    std::cout << "parameters:\n";
    for (const auto& [name, v] : m.parameters)
      std::cout << fmt::format("  {:<14} {}\n", name, v.width() <= 1e-12 * v.magnitude() ? fmt::format("{:.12g}", v.midpoint()) : to_string(v));
  }
  if (m.suspension.n > 0)
    std::cout << fmt::format("suspension: {0}x{0} K_s and B_s from {1} (eigenvalues use the symmetric part)\n",
                             m.suspension.n, m.suspension.file.string());
  return exit_code::kSuccess;
}

}  // namespace

void register_info(CLI::App& app, CommandRunner& runner) {
  auto* cmd = app.add_subcommand("info", "show the coordinates, domain, masses and suspension of a model");
  static std::string model;
  static bool json = false;
  cmd->add_option("model", model, "model file (YAML)")->required();
  cmd->add_flag("--json", json, "JSON output (for scripts)");
  cmd->callback([&runner] { runner = [] { return guarded([] { return info(model, json); }); }; });
}

}  // namespace fbv::cli
