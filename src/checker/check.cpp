#include "fbv/checker/check.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "fbv/bnb/box.hpp"
#include "fbv/conditions/certificate.hpp"
#include "fbv/checker/mpfi_elementary.hpp"
#include "fbv/problems/constant_problem.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/io/input_file.hpp"

namespace fbv {
namespace {

namespace fs = std::filesystem;

// Under --exact the inclusion functions see MPFI's enclosures, a few ulps tighter than the fast
// core's, and the steps that are not inclusion-isotone (midpoint preconditioning, approximate
// eigenvectors) can carry that into the last digits of a bound, to either side. A recomputed
// number that differs from the claimed one by at most kExactRelativeSlack confirms the claim;
// so does one that is tighter, on the side the claim bounds (a proven upper bound lower, a proven
// lower bound higher), by at most kExactTighterSlack: MPFI's narrower ranges pass through
// cancellations (skew parts near 1e-4 of entries near 40) and eigenvalue bounds, which leave
// them measured at up to 6e-10 (a leaf of the 6-joint Jaco's k_g), always tighter. A looser
// claim than that is refused as not what the proof proves. The conditions are derived from the
// recomputed numbers in any case. The fast replay must reproduce the search bit for bit.
constexpr double kExactRelativeSlack = 1e-12;
constexpr double kExactTighterSlack = 1e-6;

// The side to which a recomputed number may move and still confirm the claimed one.
enum class Confirming { kLower, kHigher };

// The minima over ||x_p|| <= k_x: replayed over the ball of the re-derived k_x.
bool over_the_k_x_ball(ConstantId id) { return info_of(id).domain == ConstantDomain::kKxBall; }

bool same_interval(const Interval& a, const Interval& b) { return a.lower() == b.lower() && a.upper() == b.upper(); }

class Replay {
 public:
  Replay(CheckReport& report, const CheckOptions& options) : r_(report), exact_(options.exact) {}

  bool expect(bool ok, const std::string& line) {
    (ok ? r_.passed : r_.failed).push_back(line);
    return ok;
  }
  // A check whose success is summed up in another line: only a failure is reported.
  bool require(bool ok, const std::string& failure) {
    if (!ok) r_.failed.push_back(failure);
    return ok;
  }
  void note(const std::string& line) { r_.not_checked.push_back(line); }

  // Bit for bit in the fast replay; under --exact within kExactRelativeSlack, or within
  // kExactTighterSlack on the `confirming` side.
  bool agrees(double recomputed, double claimed, Confirming confirming) const {
    if (recomputed == claimed) return true;
    if (!exact_ || !std::isfinite(recomputed) || !std::isfinite(claimed)) return false;
    const double scale = std::fmax(std::fabs(recomputed), std::fabs(claimed));
    const bool tighter = confirming == Confirming::kLower ? recomputed < claimed : recomputed > claimed;
    return std::fabs(recomputed - claimed) <= (tighter ? kExactTighterSlack : kExactRelativeSlack) * scale;
  }
  // An enclosure confirms a claimed one it lies inside.
  bool agrees(const Interval& recomputed, const Interval& claimed) const {
    return agrees(recomputed.lower(), claimed.lower(), Confirming::kHigher) &&
           agrees(recomputed.upper(), claimed.upper(), Confirming::kLower);
  }

  // Every file the certificate hashes is a regular file with that digest; the model and the
  // gains are among them. False: nothing below means anything.
  bool inputs_unchanged(const Certificate& c, const fs::path& folder) {
    bool ok = true;
    std::set<std::string> hashed;
    for (const auto& [path, digest] : c.input_sha256) {
      hashed.insert(path);
      try {
        const bool same = sha256_of_file(folder / path) == digest;
        ok = expect(same, "input " + path + (same ? " unchanged" : " changed since certification: certify again")) && ok;
      } catch (const InputError& e) {
        ok = expect(false, "input " + path + ": " + e.what());
      }
    }
    for (const auto& [role, path] : {std::pair{"model", c.model}, std::pair{"gains", c.gains}})
      if (!hashed.count(path)) ok = expect(false, std::string("the ") + role + " file " + path + " is not among the hashed inputs");
    return ok;
  }

  // The hash table names exactly the files the loaders read.
  bool inputs_are_what_the_loaders_read(const Certificate& c, const RobotModel& robot, const Gains& gains, const fs::path& folder) {
    std::vector<std::string> read;
    for (const auto& [path, file] : certified_inputs(robot, gains, folder)) read.push_back(path);
    std::set<std::string> hashed;
    for (const auto& [path, digest] : c.input_sha256) hashed.insert(path);
    bool ok = true;
    for (const auto& p : read)
      if (!hashed.count(p)) ok = expect(false, "input " + p + " is read by the loaders but not hashed by the certificate");
    for (const auto& p : hashed)
      if (std::find(read.begin(), read.end(), p) == read.end())
        ok = expect(false, "input " + p + " is hashed but neither the model nor the gains loader reads it");
    if (ok) expect(true, fmt::format("the certificate hashes exactly the {} files the loaders read", read.size()));
    return ok;
  }

  bool domain_is_the_models(const Certificate& c, const RobotModel& robot) {
    bool same = c.domain.size() == robot.coordinates.size();
    for (std::size_t i = 0; same && i < c.domain.size(); ++i)
      same = c.domain[i].first == robot.coordinates[i].name && same_interval(c.domain[i].second, robot.coordinates[i].range);
    return expect(same, "domain is the model's (coordinates, order and ranges)");
  }

  bool alpha_is_the_gains(const Certificate& c, const Gains& gains) {
    if (gains.alpha)
      return expect(!c.alpha_chosen && same_interval(c.alpha, *gains.alpha),
                    fmt::format("alpha is the gains file's {}", to_string(*gains.alpha)));
    return expect(c.alpha_chosen && c.alpha.lower() > 0.0,
                  fmt::format("alpha = {} was chosen by fbverify (the gains file gives none); conditions re-derived for it",
                              to_string(c.alpha)));
  }

  // The constant, recomputed from its cover and witness; nullopt when the cover is not a cover
  // of the constant's own problem (nothing to replay).
  std::optional<CertifiedConstant> constant(const RobotModel& robot, const CertificateConstant& e, const ConstantProblem& p) {
    const std::string name = to_string(e.id);
    const bool supremum = p.sense() == Sense::kSupremum;
    const char* sense = supremum ? "a supremum" : "an infimum";
    bool shape = require(e.sense == p.sense(), name + ": the certificate does not call it " + sense + ", which it is");
    bool same_domain = e.cover_coordinates == p.coordinates && e.cover.domain.size() == p.domain.size();
    for (std::size_t i = 0; same_domain && i < p.domain.size(); ++i) same_domain = same_interval(e.cover.domain[i], p.domain[i]);
    shape = require(same_domain, fmt::format("{}: the cover's domain is not the constant's ({} coordinates {}, with their ranges)",
                                             name, p.coordinates.size(), fmt::join(p.coordinates, ", "))) && shape;
    shape = require(e.cover.minimizing == !supremum, name + ": the cover does not " + (supremum ? "maximise" : "minimise")) && shape;
    if (!shape) return std::nullopt;

    std::vector<double> leaves;
    double extreme;
    try {
      extreme = replay_cover(p, e.cover, leaves);
    } catch (const std::invalid_argument& err) {
      expect(false, name + ": " + err.what());
      return std::nullopt;
    }
    std::size_t differing = 0;
    const Confirming proven_side = supremum ? Confirming::kLower : Confirming::kHigher;
    for (std::size_t i = 0; i < leaves.size(); ++i) differing += !agrees(leaves[i], e.cover.leaf_bound[i], proven_side);
    require(differing == 0, fmt::format("{}: {} of the {} recorded leaf bounds differ from the re-evaluated ones", name, differing,
                                        leaves.size()));
    const Interval proven = to_constant(p, extreme);

    const auto attained = witness_value(robot, e, p);
    if (!attained) return std::nullopt;
    CertifiedConstant c;
    c.id = e.id;
    c.lower = supremum ? attained->lower() : proven.lower();
    c.upper = supremum ? proven.upper() : attained->upper();
    c.witness = e.witness;
    c.cover = e.cover;
    c.cover_coordinates = e.cover_coordinates;
    if (!require(c.lower <= c.upper, fmt::format("{}: the witness's value {} lies beyond the proven bound {}", name,
                                                 supremum ? c.lower : c.upper, supremum ? c.upper : c.lower)))
      return std::nullopt;
    const bool agree = agrees(c.lower, e.lower, Confirming::kHigher) && agrees(c.upper, e.upper, Confirming::kLower);
    c.valid = e.id != ConstantId::kKx || !equilibria_may_reach_passive_boundary(robot, e.cover);
    const bool ball = over_the_k_x_ball(e.id);
    std::string line = fmt::format("{}: {} over its {} coordinates{}; {} leaves partition the domain; re-derived [{:.{}g}, {:.{}g}]{}",
                                   name, sense, p.coordinates.size(),
                                   ball ? fmt::format(" with ||x_p|| <= {:.17g}", ball_radius_) : std::string(), leaves.size(),
                                   c.lower, agree ? 10 : 17, c.upper, agree ? 10 : 17,
                                   c.valid ? "" : ", NOT proven (equilibria may reach the passive boundary)");
    if (!agree) line += fmt::format(", the certificate claims [{:.17g}, {:.17g}]", e.lower, e.upper);
    else if (c.lower != e.lower || c.upper != e.upper) line += " (confirms the claim within --exact's slack; the conditions use the re-derived one)";
    if (c.valid != e.valid) line += std::string(", which the certificate's `valid: ") + (e.valid ? "true" : "false") + "` contradicts";
    expect(agree && c.valid == e.valid && differing == 0, line);
    return c;
  }

 private:
  // Re-evaluates every node of the cover with the problem's inclusion function, each node's
  // bound being the tighter of its own and its parent's (both hold on it); returns the extreme
  // leaf bound and every leaf's, in preorder. Throws std::invalid_argument if the splits are
  // not a complete bisection tree of the domain with one bound per leaf.
  static double replay_cover(const ConstantProblem& p, const bnb::Cover& cover, std::vector<double>& leaves) {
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
      if (next >= cover.splits.size()) throw std::invalid_argument("cover: the split sequence ends early");
      const int dim = cover.splits[next++];
      if (dim >= static_cast<int>(n.box.size()) || (dim >= 0 && !bnb::splittable(n.box, dim)))
        throw std::invalid_argument("cover: a split that cannot be made");
      const bnb::Evaluation e = p.objective->evaluate(n.box);
      const double own = e.infeasible ? none : (minimizing ? e.value.lower() : e.value.upper());
      const double bound = minimizing ? std::fmax(own, n.inherited) : std::fmin(own, n.inherited);
      if (dim < 0) {
        leaves.push_back(bound);
        extreme = minimizing ? std::fmin(extreme, bound) : std::fmax(extreme, bound);
        continue;
      }
      auto [left, right] = bnb::bisect(n.box, dim);
      stack.push_back({std::move(right), bound});
      stack.push_back({std::move(left), bound});
    }
    if (next != cover.splits.size()) throw std::invalid_argument("cover: splits after the tree is complete");
    if (leaves.size() != cover.leaf_bound.size())
      throw std::invalid_argument(fmt::format("cover: {} leaf bounds recorded for {} leaves", cover.leaf_bound.size(), leaves.size()));
    return extreme;
  }

  static Interval to_constant(const ConstantProblem& p, double v) {
    RoundingScope rounding;
    return p.to_constant ? p.to_constant(v) : Interval(v);
  }

  // The constant's value at the witness (an enclosure), which lies in the problem's domain; a
  // witness under a payload range names the admissible payload it was attained at.
  std::optional<Interval> witness_value(const RobotModel& robot, const CertificateConstant& e, const ConstantProblem& p) {
    const std::string name = to_string(e.id);
    const std::size_t n = p.coordinates.size();
    bool ok = e.witness.size() >= n;
    std::vector<double> point;
    for (std::size_t i = 0; ok && i < n; ++i) {
      ok = e.witness[i].first == p.coordinates[i] && p.domain[i].contains(e.witness[i].second);
      point.push_back(ok ? e.witness[i].second : 0.0);
    }
    if (!require(ok, name + ": the witness does not name the constant's coordinates, in order, inside its domain")) return std::nullopt;
    const std::vector<std::pair<std::string, double>> extra(e.witness.begin() + static_cast<std::ptrdiff_t>(n), e.witness.end());
    std::optional<RobotModel> at;
    std::optional<ConstantProblem> at_problem;
    if (!extra.empty()) {
      const auto index = recorded_candidate(extra);
      const auto candidates = robot.payload ? payload_candidates(*robot.payload) : std::vector<PayloadPoint>{};
      const bool known = index && *index >= 0 && *index < static_cast<int>(candidates.size()) &&
                         extra == witness_entries(candidates, *index);
      if (!require(known, name + ": the witness's payload is not one of the model's admissible payload candidates")) return std::nullopt;
      at.emplace(at_payload(robot, candidates[*index]));
      at_problem.emplace(constant_problem(*at, e.id, ball_radius_));
    }
    RoundingScope rounding;
    const bnb::Witness w = (at_problem ? *at_problem : p).objective->witness(point);
    const bool supremum = p.sense() == Sense::kSupremum;
    if (!require(w.valid, name + ": the witness is not a feasible point")) return std::nullopt;
    return to_constant(p, supremum ? w.value.lower() : w.value.upper());
  }

 public:
  double ball_radius_ = 0;  // of the minima over ||x_p|| <= k_x, once k_x is re-derived

 private:
  CheckReport& r_;
  bool exact_;
};

}  // namespace

ReusedConstants reuse_certified_constants(const fs::path& file, const RobotModel& robot) {
  ReusedConstants out;
  const auto json = nlohmann::json::parse(read_input_file(file, kMaxCertificateFileBytes, "--constants file"), nullptr, false);
  const bool certificate = json.is_object() && json.contains("format") && json["format"] == kCertificateFormatName;
  if (!certificate) {
    if (!json.is_object() || !json.contains("constants") || !json["constants"].is_object())
      throw InputError({file.string()}, "--constants takes a certificate (--cert of --certify or tune) or the JSON of "
                                        "`fbverify constants --json`; this file is neither");
    out.notes.push_back(file.string() + ": the JSON of `constants` has no covers, so none of its bounds is a proof: every "
                                        "constant is searched (give the certificate that --cert writes to reuse a proof)");
    return out;
  }
  const Certificate cert = CertificateFile::read(file);
  std::set<std::string> digests;
  std::string model_digest;
  for (const auto& [path, digest] : cert.input_sha256) {
    digests.insert(digest);
    if (path == cert.model) model_digest = digest;
  }
  bool same_model = model_digest == sha256_of_file(robot.model_file);
  for (const auto& f : robot.input_files) same_model = same_model && digests.count(sha256_of_file(f));
  if (!same_model) {
    out.notes.push_back(file.string() + ": certifies another model (its model files hash differently from " +
                        robot.model_file.string() + "'s): nothing reused, every constant is searched");
    return out;
  }

  CheckReport report;
  Replay replay(report, {});
  std::vector<ConstantId> reused, searched;
  bool have_k_x = false;
  std::vector<ConstantId> order = constants_the_conditions_use();
  std::stable_partition(order.begin(), order.end(), [](ConstantId id) { return id == ConstantId::kKx; });
  for (const ConstantId id : order) {
    const auto entry = std::find_if(cert.constants.begin(), cert.constants.end(), [&](const auto& e) { return e.id == id; });
    const bool ball = over_the_k_x_ball(id);
    std::optional<CertifiedConstant> c;
    const std::size_t failed_before = report.failed.size();
    if (entry != cert.constants.end() && (!ball || have_k_x))
      c = replay.constant(robot, *entry, constant_problem(robot, id, ball ? replay.ball_radius_ : 0.0));
    if (!c || report.failed.size() != failed_before || !c->valid) {
      searched.push_back(id);
      continue;
    }
    if (id == ConstantId::kKx) have_k_x = true, replay.ball_radius_ = c->upper;
    reused.push_back(id);
    out.constants.push_back(std::move(*c));
  }
  if (!reused.empty())
    out.notes.push_back(fmt::format("{}: reused {} (each cover replayed on this model)", file.string(), fmt::join(names_of(reused), ", ")));
  if (!searched.empty())
    out.notes.push_back(fmt::format("{}: searched {} (not in the certificate, not replaying bit for bit{})", file.string(),
                                    fmt::join(names_of(searched), ", "), have_k_x ? "" : ", or a minimum over the ball of a k_x not reused"));
  return out;
}

int exit_code_of(const CheckReport& report) {
  if (!report.replays()) return exit_code::kCertificateRejected;
  switch (report.verdict) {
    case Verdict::kCertified: return exit_code::kSuccess;
    case Verdict::kNotCertified: return exit_code::kNotCertified;
    case Verdict::kInconclusive: return exit_code::kInconclusive;
  }
  return exit_code::kInternal;
}

CheckReport check_certificate(const fs::path& file, const CheckOptions& options) {
  // Before anything is evaluated (the model's constant subexpressions too).
  const ElementaryBackendScope backend(options.exact ? mpfi_backend() : libm_backend());
  const Certificate cert = CertificateFile::read(file);
  CheckReport report;
  report.elementary_functions = elementary_backend().name;
  report.elementary_functions_proven = elementary_backend().proven;
  Replay replay(report, options);
  const fs::path folder = file.parent_path().empty() ? "." : file.parent_path();

  // What the certificate is about comes first: while it is in doubt, replaying covers proves
  // nothing (and costs the most), so a failure there ends the check.
  bool about = replay.expect(cert.transcendental_assumption == kTranscendentalAssumption,
                             "the transcendental assumption is this fbverify's");
  about = replay.expect(cert.scope == kCertificateScope, "the stated scope is this fbverify's") && about;
  if (!replay.inputs_unchanged(cert, folder) || !about) return report;
  std::optional<RobotModel> robot;
  std::optional<Gains> gains;
  try {
    robot.emplace(load_robot_model(folder / cert.model));
    gains.emplace(load_gains(folder / cert.gains, *robot, {.assume_integral = cert.assume_integral}));
  } catch (const InputError& e) {
    replay.expect(false, std::string("the inputs do not load: ") + e.what());
    return report;
  }
  if (cert.assume_integral)
    replay.note("the certificate assumes --assume-integral: it is about the PID of the `i:` values even where the gains "
                "file's controller clamps the integral term to 0");
  about = replay.inputs_are_what_the_loaders_read(cert, *robot, *gains, folder);
  about = replay.domain_is_the_models(cert, *robot) && about;
  if (!replay.alpha_is_the_gains(cert, *gains) || !about) return report;

  // Exactly the constants the conditions use, each once; k_x first (its bound is the radius of
  // the minima over ||x_p|| <= k_x).
  const std::vector<ConstantId>& needed = constants_the_conditions_use();
  std::vector<const CertificateConstant*> entries;
  bool complete = true;
  for (const ConstantId id : needed) {
    const auto n = std::count_if(cert.constants.begin(), cert.constants.end(), [&](const auto& e) { return e.id == id; });
    const auto it = std::find_if(cert.constants.begin(), cert.constants.end(), [&](const auto& e) { return e.id == id; });
    complete = replay.require(n == 1, std::string(to_string(id)) + (n == 0 ? " is missing" : " appears more than once")) && complete;
    if (n >= 1) entries.push_back(&*it);
  }
  for (const auto& e : cert.constants)
    if (std::find(needed.begin(), needed.end(), e.id) == needed.end())
      complete = replay.expect(false, std::string(to_string(e.id)) +
                                          " is not a constant the conditions use: a certificate carries exactly those");
  std::stable_partition(entries.begin(), entries.end(), [](const auto* e) { return e->id == ConstantId::kKx; });
  ConstantsReport constants;
  for (const CertificateConstant* e : entries) {
    const bool ball = over_the_k_x_ball(e->id);
    const ConstantProblem problem = constant_problem(*robot, e->id, ball ? replay.ball_radius_ : 0.0);
    const auto c = replay.constant(*robot, *e, problem);
    if (!c) {
      complete = false;
      continue;
    }
    // The minima must hold over the ball of the k_x the conditions use, the re-derived one; the
    // cover was searched over the claimed one's ball. The larger holds both (--exact may move
    // k_x by an ulp either way), and is what the minima are replayed over.
    if (e->id == ConstantId::kKx) replay.ball_radius_ = std::fmax(c->upper, e->upper);
    constants.constants.push_back(*c);
  }
  if (!complete) return report;

  const ConditionConstants cc = condition_constants(constants);
  const std::vector<ConditionResult> conditions = evaluate_conditions(cc, *gains, cert.alpha);
  bool same = conditions.size() == cert.conditions.size();
  for (std::size_t i = 0; same && i < conditions.size(); ++i) {
    const ConditionResult& a = conditions[i];
    const CertificateCondition& b = cert.conditions[i];
    same = a.id == b.id && a.truth == b.truth && a.decides == b.decides && replay.agrees(a.value, b.value) &&
           replay.agrees(a.threshold, b.threshold) && replay.agrees(a.margin, b.margin);
  }
  std::string re_derived;
  for (const auto& c : conditions) re_derived += fmt::format(" ({}) {};", to_string(c.id), to_string(c.truth));
  replay.expect(same, "conditions re-derived:" + re_derived + (same ? "" : " the certificate claims otherwise"));
  report.verdict = verdict_of(conditions);
  replay.expect(report.verdict == cert.verdict, std::string("verdict re-derived: ") + to_string(report.verdict) +
                                                    (report.verdict == cert.verdict ? "" : std::string(", the certificate claims ") +
                                                                                              to_string(cert.verdict)));
  return report;
}

}  // namespace fbv
