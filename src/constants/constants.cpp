#include "fbv/constants/constants.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "fbv/io/input_error.hpp"

namespace fbv {

namespace detail {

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

CertifiedConstant from_result(ConstantId id, const bnb::Result& r, const std::vector<std::string>& coordinates) {
  CertifiedConstant c;
  c.id = id;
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

bnb::Result search(const ConstantProblem& p, const bnb::Box& domain, const bnb::Options& engine) {
  return p.sense() == Sense::kSupremum ? bnb::maximize(*p.objective, domain, engine)
                                       : bnb::minimize(*p.objective, domain, engine);
}

}  // namespace detail

CertifiedConstant constant_of_result(const RobotModel& robot, const ConstantProblem& p, bnb::Result r) {
  if (p.to_constant) {
    RoundingScope rounding;
    r.lower = p.to_constant(r.lower).lower();
    r.upper = p.to_constant(r.upper).upper();
  }
  CertifiedConstant c = detail::from_result(p.id, r, p.coordinates);
  c.note = p.note;
  if (p.id == ConstantId::kKx && equilibria_may_reach_passive_boundary(robot, c.cover)) {
    c.valid = false;
    c.note += "; NOT PROVEN: equilibria may reach the boundary of the passive domain (and beyond "
              "it, where D says nothing): widen the passive ranges";
  }
  return c;
}

CertifiedConstant certify_constant(const RobotModel& robot, ConstantId id, const ConstantsOptions& options,
                                   double ball_radius) {
  const ConstantProblem p = constant_problem(robot, id, ball_radius);
  return constant_of_result(robot, p, detail::search(p, p.domain, detail::engine_options(options, to_string(id))));
}

CertifiedConstant certify_ball_minimum(const RobotModel& robot, ConstantId id, const Interval& k_x,
                                       const ConstantsOptions& options) {
  CertifiedConstant proof = certify_constant(robot, id, options, k_x.upper());
  // No proven equilibrium (k_x.lower = -inf): the exact k_x may be 0, and so the ball {0}.
  const double witness_radius = std::fmax(k_x.lower(), 0.0) * (1 - 1e-9);
  const CertifiedConstant attained = certify_constant(robot, id, options, witness_radius);
  // The attained side is the witness value in the small ball only: the proof's own witness lies
  // in the ball of k_x.upper, possibly outside the exact ball, where lambda_min can be smaller
  // than the exact infimum (taking the smaller of the two made `upper` fall below it).
  proof.upper = attained.upper;
  proof.witness = attained.witness;
  proof.note = "proven over ||x_p|| <= " + std::to_string(k_x.upper()) + " (k_x upper); witness within ||x_p|| <= " +
               std::to_string(std::fmax(k_x.lower(), 0.0)) + " (k_x lower)";
  return proof;
}

ConstantsReport compute_constants(const RobotModel& robot, const ConstantsOptions& options,
                                  const std::vector<ConstantId>& ids, const std::vector<CertifiedConstant>& proven) {
  ConstantsReport report;
  report.model = robot.name;
  for (const auto& c : robot.coordinates) report.domain.emplace_back(c.name, c.range);
  const auto wanted = [&ids](ConstantId id) { return ids.empty() || std::find(ids.begin(), ids.end(), id) != ids.end(); };
  auto& out = report.constants;
  // A proven bound that left the doubles bounds nothing a condition can use and is no result to
  // print: the model's numbers (a mass of 1e308) overflow the dynamics.
  const auto add = [&](CertifiedConstant c) {
    if (!std::isfinite(c.conservative()) || std::isnan(c.lower) || std::isnan(c.upper))
      throw InputError({robot.model_file.string()},
                       fmt::format("the proven bound of {} is {}: the model's numbers (masses, inertias, lengths, gravity, "
                                   "suspension) overflow double arithmetic; check their units",
                                   c.name(), c.conservative()));
    out.push_back(std::move(c));
  };
  const auto proven_one = [&proven](ConstantId id) {
    const auto it = std::find_if(proven.begin(), proven.end(), [&](const CertifiedConstant& c) { return c.id == id; });
    return it == proven.end() ? nullptr : &*it;
  };
  const bool ball_minima = wanted(ConstantId::kMinLambdaMinKs) || wanted(ConstantId::kMinLambdaMinBs);
  const CertifiedConstant* proven_k_x = proven_one(ConstantId::kKx);
  std::optional<Interval> k_x_enclosure;
  for (const ConstantInfo& info : constant_table()) {
    const ConstantId id = info.id;
    const bool of_the_suspension = info.family == ConstantFamily::kSuspension || info.family == ConstantFamily::kEquilibrium;
    if (robot.n_passive == 0 && of_the_suspension) continue;
    if (id == ConstantId::kKx) {
      if (!wanted(id) && !ball_minima) continue;
      add(proven_k_x ? *proven_k_x : certify_constant(robot, id, options));
      k_x_enclosure = Interval(out.back().lower, out.back().upper);
    } else if (info.domain == ConstantDomain::kKxBall) {
      // Over the ball of this k_x: a proven minimum only with the k_x it was proven over.
      if (!wanted(id)) continue;
      const CertifiedConstant* c = proven_k_x ? proven_one(id) : nullptr;
      add(c ? *c : certify_ball_minimum(robot, id, *k_x_enclosure, options));
    } else if (wanted(id)) {
      // The proven one if there is one, else the search's.
      const CertifiedConstant* c = proven_one(id);
      add(c ? *c : certify_constant(robot, id, options));
    }
  }
  return report;
}

}  // namespace fbv
