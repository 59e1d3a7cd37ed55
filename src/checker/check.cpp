#include "fbv/checker/check.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fbv/bnb/cover.hpp"
#include "fbv/certify/certificate.hpp"
#include "fbv/certify/conditions.hpp"
#include "fbv/checker/mpfi_elementary.hpp"
#include "fbv/constants/constants.hpp"

#include <fmt/format.h>
#include "fbv/io/input_error.hpp"

namespace fbv {
namespace {

double exact(const nlohmann::json& s) { return std::strtod(s.get<std::string>().c_str(), nullptr); }
Interval exact_interval(const nlohmann::json& j) { return Interval(exact(j[0]), exact(j[1])); }

bnb::Cover read_cover(const nlohmann::json& j) {
  bnb::Cover c;
  c.minimizing = j.at("minimizing").get<bool>();
  for (const auto& d : j.at("domain")) c.domain.push_back(exact_interval(d));
  for (char ch : j.at("splits").get<std::string>()) c.splits.push_back(ch == '.' ? -1 : static_cast<std::int16_t>(ch - 'a'));
  for (const auto& b : j.at("leaf_bounds")) c.leaf_bound.push_back(exact(b));
  return c;
}

// Re-evaluates every node of the cover with the problem's inclusion function, each node's bound
// being the tighter of its own and its parent's (both hold on it), and returns the extreme leaf
// bound: the largest upper bound when maximising, the smallest lower bound when minimising.
double replay_cover(const ConstantProblem& p, const bnb::Cover& cover) {
  RoundingScope rounding;
  const bool minimizing = cover.minimizing;
  const double none = minimizing ? INFINITY : -INFINITY;
  double extreme = none;
  struct Node {
    bnb::Box box;
    double inherited;
  };
  std::vector<Node> stack{{cover.domain, -none}};
  std::size_t next = 0;
  while (!stack.empty()) {
    Node n = std::move(stack.back());
    stack.pop_back();
    const bnb::Evaluation e = p.objective->evaluate(n.box);
    const double own = e.infeasible ? none : (minimizing ? e.value.lower() : e.value.upper());
    const double bound = minimizing ? std::fmax(own, n.inherited) : std::fmin(own, n.inherited);
    const int dim = cover.splits.at(next++);
    if (dim < 0) {
      extreme = minimizing ? std::fmin(extreme, bound) : std::fmax(extreme, bound);
      continue;
    }
    auto [left, right] = bnb::bisect(n.box, dim);
    stack.push_back({std::move(right), bound});
    stack.push_back({std::move(left), bound});
  }
  return extreme;
}

// Under --exact the inclusion functions see MPFI's enclosures, a few ulps tighter than the fast
// core's, and the steps that are not inclusion-isotone (midpoint preconditioning, approximate
// eigenvectors) can carry that into the last digits of a bound, to either side. A re-derived
// bound that misses the claimed one by at most this relative amount confirms the claim, and the
// conditions are re-derived from the bound this replay proves; a larger miss is a failure.
constexpr double kExactRelativeSlack = 1e-12;

Interval to_constant(const ConstantProblem& p, double v) {
  RoundingScope rounding;
  return p.to_constant ? p.to_constant(v) : Interval(v);
}

}  // namespace

CheckReport check_certificate(const std::filesystem::path& file, const CheckOptions& options) {
  // Before anything is evaluated (the model's constant subexpressions too).
  const ElementaryBackendScope backend(options.exact ? mpfi_backend() : libm_backend());
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot read the certificate");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError({file.string()}, std::string("not a JSON certificate: ") + e.what());
  }
  if (!j.contains("fbverify_certificate") || j["fbverify_certificate"] != kCertificateFormat)
    throw InputError({file.string()}, "not an fbverify certificate of format " + std::to_string(kCertificateFormat));
  CheckReport r;
  r.elementary_functions = elementary_backend().name;
  r.elementary_functions_proven = elementary_backend().proven;
  const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();

  for (const auto& [path, digest] : j["inputs"]["sha256"].items()) {
    const std::filesystem::path p = folder / path;
    std::string actual;
    try {
      actual = sha256_of_file(p);
    } catch (const InputError&) {
      r.failed.push_back("input " + path + " is missing");
      continue;
    }
    (actual == digest.get<std::string>() ? r.passed : r.failed).push_back("input " + path + (actual == digest ? " unchanged" : " changed since certification"));
  }
  if (!r.failed.empty()) return r;  // nothing below means anything for other inputs

  const RobotModel robot = load_robot_model(folder / j["inputs"]["model"].get<std::string>());
  const Gains gains = load_gains(folder / j["inputs"]["gains"].get<std::string>(), robot);
  bool domain_ok = true;
  for (const auto& c : robot.coordinates) {
    const auto& d = j["domain"][c.name];
    domain_ok = domain_ok && !d.is_null() && exact_interval(d).lower() == c.range.lower() && exact_interval(d).upper() == c.range.upper();
  }
  (domain_ok ? r.passed : r.failed).push_back("domain is the model's domain");

  ConstantsReport report;
  for (const auto& [name, e] : j["constants"].items()) {
    CertifiedConstant c;
    c.name = name;
    c.sense = e["sense"] == "supremum" ? Sense::kSupremum : Sense::kInfimum;
    c.lower = exact(e["enclosure"][0]);
    c.upper = exact(e["enclosure"][1]);
    c.valid = e["valid"].get<bool>();
    if (e.contains("witness"))
      for (const auto& [coordinate, v] : e["witness"].items()) c.witness.emplace_back(coordinate, exact(v));
    report.constants.push_back(c);
    const bnb::Cover cover = read_cover(e["cover"]);
    bool prefix_ok = cover.domain.size() <= robot.coordinates.size();
    for (std::size_t i = 0; prefix_ok && i < cover.domain.size(); ++i)
      prefix_ok = cover.domain[i].lower() == robot.coordinates[i].range.lower() && cover.domain[i].upper() == robot.coordinates[i].range.upper();
    double extreme = cover.minimizing ? INFINITY : -INFINITY;
    std::size_t leaves = 0;
    try {
      bnb::for_each_leaf(cover, [&](const bnb::Box&, double b) {
        ++leaves;
        extreme = cover.minimizing ? std::fmin(extreme, b) : std::fmax(extreme, b);
      });
    } catch (const std::invalid_argument& err) {
      r.failed.push_back(name + ": " + err.what());
      continue;
    }
    const bool supremum = c.sense == Sense::kSupremum;
    (prefix_ok && supremum != cover.minimizing ? r.passed : r.failed).push_back(name + ": cover domain is the model's domain");
    // The suspension minima are proven over ||x_p|| <= the certified k_x.
    const double radius = j["constants"].contains("k_x") ? exact(j["constants"]["k_x"]["enclosure"][1]) : 0.0;
    const ConstantProblem problem = constant_problem(robot, name, radius);
    const Interval replayed = to_constant(problem, replay_cover(problem, cover));
    const double proven = supremum ? replayed.upper() : replayed.lower();
    double& claimed = supremum ? report.constants.back().upper : report.constants.back().lower;
    const bool proves_claim = supremum ? proven <= claimed : proven >= claimed;
    const bool near_claim = options.exact && std::fabs(proven - claimed) <= kExactRelativeSlack * std::fabs(claimed);
    std::string line = fmt::format("{}: {} leaves partition the domain; re-evaluated, they prove {} {:.{}g}", name,
                                   leaves, supremum ? "<=" : ">=", proven, proves_claim ? 10 : 17);
    if (!proves_claim) line += fmt::format(" (the certificate claims {:.17g})", claimed);
    if (!proves_claim && near_claim) {
      line += "; the conditions use the proven bound";
      claimed = proven;
    }
    (proves_claim || near_claim ? r.passed : r.failed).push_back(line);
    std::vector<double> point;
    for (const auto& coordinate : problem.coordinates)
      for (const auto& [n, v] : c.witness)
        if (n == coordinate) point.push_back(v);
    bool witness_ok = point.size() == problem.coordinates.size();
    // A witness under a payload range names the admissible payload it was attained at.
    std::optional<RobotModel> at;
    std::optional<ConstantProblem> at_problem;
    if (const auto index = recorded_candidate(c.witness); index && robot.payload) {
      const auto candidates = payload_candidates(*robot.payload);
      witness_ok = witness_ok && *index < static_cast<int>(candidates.size());
      if (witness_ok) {
        for (const auto& entry : witness_entries(candidates, *index))
          witness_ok = witness_ok && std::find(c.witness.begin(), c.witness.end(), entry) != c.witness.end();
        at.emplace(at_payload(robot, candidates[*index]));
        at_problem.emplace(constant_problem(*at, name, radius));
      }
    }
    if (witness_ok) {
      RoundingScope rounding;
      const bnb::Witness w = (at_problem ? *at_problem : problem).objective->witness(point);
      const Interval value = to_constant(problem, supremum ? w.value.lower() : w.value.upper());
      witness_ok = w.valid && (supremum ? value.lower() >= c.lower : value.upper() <= c.upper);
    }
    (witness_ok ? r.passed : r.failed).push_back(name + ": the witness attains the claimed " + (supremum ? "lower" : "upper") + " side");
  }
  const ConditionConstants cc = condition_constants(report);
  const Interval alpha = exact_interval(j["alpha"]);
  const auto conditions = evaluate_conditions(cc, gains, alpha);
  for (const auto& rec : j["conditions"]) {
    bool same = false;
    for (const auto& c : conditions)
      if (c.id == rec["id"]) same = rec["truth"] == to_string(c.truth);
    (same ? r.passed : r.failed).push_back("condition (" + rec["id"].get<std::string>() + ") re-derived: " + rec["truth"].get<std::string>());
  }
  const bool verdict_same = j["verdict"] == to_string(verdict_of(conditions));
  (verdict_same ? r.passed : r.failed).push_back("verdict re-derived: " + j["verdict"].get<std::string>());
  return r;
}

}  // namespace fbv
