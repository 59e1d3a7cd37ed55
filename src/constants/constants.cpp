#include "fbv/constants/constants.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fbv/io/input_error.hpp"

namespace fbv {

const CertifiedConstant* ConstantsReport::find(const std::string& name) const {
  for (const auto& c : constants)
    if (c.name == name) return &c;
  return nullptr;
}

const CertifiedConstant& ConstantsReport::get(const std::string& name) const {
  if (const CertifiedConstant* c = find(name)) return *c;
  throw std::out_of_range("no constant named " + name);
}

double ConstantProblem::estimate(std::span<const double> x) const {
  const double v = objective->estimate(x);
  if (!to_constant || std::isnan(v)) return v;
  RoundingScope rounding;
  return to_constant(v).midpoint();
}

namespace {
ConstantProblem rigid_body_problem(const RobotModel& robot, const std::string& name) {
  if (name == "lambda_max_H" || name == "lambda_min_H") return detail::mass_matrix_problem(robot, name);
  if (name == "max_norm_g" || name == "k_g") return detail::gravity_problem(robot, name);
  if (name == "k_C") return detail::coriolis_problem(robot);
  return detail::equilibrium_problem(robot);
}
}  // namespace

ConstantProblem constant_problem(const RobotModel& robot, const std::string& name, double ball_radius) {
  for (const char* rigid : {"lambda_max_H", "lambda_min_H", "max_norm_g", "k_g", "k_C", "k_x"}) {
    if (name != rigid) continue;
    ConstantProblem p = rigid_body_problem(robot, name);
    if (robot.payload && !robot.payload->is_point()) detail::witness_at_admissible_payloads(p, robot);
    return p;
  }
  return detail::suspension_problem(robot, name, ball_radius);  // throws for unknown names
}

namespace detail {

bnb::Box full_domain(const RobotModel& robot) { return robot.domain(); }

bnb::Box passive_domain(const RobotModel& robot) {
  const auto d = robot.domain();
  return bnb::Box(d.begin(), d.begin() + robot.n_passive);
}

std::vector<std::string> coordinate_names(const RobotModel& robot, bool passive_only) {
  std::vector<std::string> names;
  const int n = passive_only ? robot.n_passive : robot.nq();
  for (int i = 0; i < n; ++i) names.push_back(robot.coordinates[i].name);
  return names;
}

bnb::Options engine_options(const ConstantsOptions& o, const std::string& label) {
  bnb::Options e;
  e.relative_gap = o.relative_gap;
  // Constants whose value is 0 (e.g. a damping that vanishes at the domain's edge) have no
  // meaningful relative gap: stop when the enclosure is this narrow in absolute terms.
  e.absolute_gap = 1e-12;
  e.time_limit_seconds = o.time_limit_seconds;
  e.max_boxes = o.max_boxes;
  e.threads = o.threads;
  e.progress = o.progress;
  e.label = label;
  return e;
}

CertifiedConstant from_result(const std::string& name, Sense sense, const bnb::Result& r,
                              const std::vector<std::string>& coordinates) {
  CertifiedConstant c;
  c.name = name;
  c.sense = sense;
  c.lower = r.lower;
  c.upper = r.upper;
  for (std::size_t i = 0; i < coordinates.size() && i < r.witness.size(); ++i)
    c.witness.emplace_back(coordinates[i], r.witness[i]);
  c.witness.insert(c.witness.end(), r.witness_parameters.begin(), r.witness_parameters.end());
  c.status = r.status;
  c.boxes = r.boxes;
  c.seconds = r.seconds;
  c.milestones = r.milestones;
  c.cover_coordinates = coordinates;
  c.cover = r.cover;
  return c;
}

ConstantProblem problem_over(const RobotModel& robot, const std::string& name, Sense sense, bool passive_only) {
  ConstantProblem p;
  p.name = name;
  p.sense = sense;
  p.domain = passive_only ? passive_domain(robot) : full_domain(robot);
  p.coordinates = coordinate_names(robot, passive_only);
  return p;
}

CertifiedConstant solve(const ConstantProblem& p, const ConstantsOptions& options) {
  const auto engine = engine_options(options, p.name);
  bnb::Result r = p.sense == Sense::kSupremum ? bnb::maximize(*p.objective, p.domain, engine)
                                              : bnb::minimize(*p.objective, p.domain, engine);
  if (p.to_constant) {
    RoundingScope rounding;
    r.lower = p.to_constant(r.lower).lower();
    r.upper = p.to_constant(r.upper).upper();
  }
  return from_result(p.name, p.sense, r, p.coordinates);
}

}  // namespace detail

const std::vector<std::string>& constant_names() {
  static const std::vector<std::string> names{
      "lambda_max_H", "lambda_min_H", "max_norm_g", "k_g", "k_C", "k_K", "k_B", "k_x",
      "min_lambda_min_K_s", "min_lambda_min_B_s", "max_lambda_max_K_s", "max_lambda_max_B_s", "max_skew_K_s",
      "max_skew_B_s", "k_K_paper", "k_B_paper"};
  return names;
}

ConstantsReport compute_constants(const RobotModel& robot, const ConstantsOptions& options,
                                  const std::vector<std::string>& names, const std::vector<CertifiedConstant>& proven) {
  ConstantsReport report;
  report.model = robot.name;
  for (const auto& c : robot.coordinates) report.domain.emplace_back(c.name, c.range);
  const auto wanted = [&names](const std::string& name) {
    return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
  };
  auto& out = report.constants;
  // A proven bound that left the doubles bounds nothing a condition can use and is no result to
  // print: the model's numbers (a mass of 1e308) overflow the dynamics.
  const auto add = [&](CertifiedConstant c) {
    if (!std::isfinite(c.conservative()) || std::isnan(c.lower) || std::isnan(c.upper))
      throw InputError({robot.model_file.string()},
                       fmt::format("the proven bound of {} is {}: the model's numbers (masses, inertias, lengths, gravity, "
                                   "suspension) overflow double arithmetic; check their units",
                                   c.name, c.conservative()));
    out.push_back(std::move(c));
  };
  const auto proven_one = [&proven](const std::string& name) {
    const auto it = std::find_if(proven.begin(), proven.end(), [&](const CertifiedConstant& c) { return c.name == name; });
    return it == proven.end() ? nullptr : &*it;
  };
  // A wanted constant: the proven one if there is one, else the search's.
  const auto constant = [&](const std::string& name, const auto& search) {
    if (!wanted(name)) return;
    if (const CertifiedConstant* c = proven_one(name)) add(*c);
    else add(search());
  };
  constant("lambda_max_H", [&] { return lambda_max_H(robot, options); });
  constant("lambda_min_H", [&] { return lambda_min_H(robot, options); });
  constant("max_norm_g", [&] { return max_norm_g(robot, options); });
  constant("k_g", [&] { return k_g(robot, options); });
  constant("k_C", [&] { return k_C(robot, options); });
  if (robot.n_passive > 0) {
    constant("k_K", [&] { return k_K(robot, options); });
    constant("k_B", [&] { return k_B(robot, options); });
    const bool ball_minima = wanted("min_lambda_min_K_s") || wanted("min_lambda_min_B_s");
    if (wanted("k_x") || ball_minima) {
      const CertifiedConstant* proven_k_x = proven_one("k_x");
      add(proven_k_x ? *proven_k_x : k_x(robot, options));
      const Interval k_x_enclosure(out.back().lower, out.back().upper);
      // Over the ball of this k_x: a proven minimum only with the k_x it was proven over.
      const auto ball_minimum = [&](const std::string& name, const auto& search) {
        if (!wanted(name)) return;
        const CertifiedConstant* c = proven_k_x ? proven_one(name) : nullptr;
        add(c ? *c : search());
      };
      ball_minimum("min_lambda_min_K_s", [&] { return min_lambda_min_K_s(robot, k_x_enclosure, options); });
      ball_minimum("min_lambda_min_B_s", [&] { return min_lambda_min_B_s(robot, k_x_enclosure, options); });
    }
    constant("max_lambda_max_K_s", [&] { return max_lambda_max_K_s(robot, options); });
    constant("max_lambda_max_B_s", [&] { return max_lambda_max_B_s(robot, options); });
    for (const char* skew : {"max_skew_K_s", "max_skew_B_s"})
      constant(skew, [&] { return max_skew(robot, skew, options); });
    for (const char* paper : {"k_K_paper", "k_B_paper"})
      constant(paper, [&] { return paper_slope_constant(robot, paper, options); });
  }
  return report;
}

}  // namespace fbv
