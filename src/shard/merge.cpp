#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "fbv/io/input_error.hpp"
#include "fbv/shard/shards.hpp"

namespace fbv::shard {

namespace {

// The first field in which two jobs' plans differ, or empty: parts of one plan differ only in
// their shard index and pieces.
std::string plan_difference(const ShardJob& a, const ShardJob& b) {
  auto hashes = [](const ShardJob& j) {
    auto h = j.input_sha256;
    std::sort(h.begin(), h.end());
    return h;
  };
  if (a.tool_version != b.tool_version) return "tool_version";
  if (a.model != b.model) return "inputs.model";
  if (a.gains != b.gains) return "inputs.gains";
  if (hashes(a) != hashes(b)) return "inputs.sha256";
  if (a.assume_integral != b.assume_integral) return "assume_integral";
  if (a.shards != b.shards) return "shards";
  if (a.pieces != b.pieces) return "pieces";
  if (a.max_boxes != b.max_boxes || a.max_boxes_per_piece != b.max_boxes_per_piece || a.relative_gap != b.relative_gap)
    return "budget";
  if (a.constants.size() != b.constants.size()) return "constants";
  for (std::size_t i = 0; i < a.constants.size(); ++i) {
    const ShardConstant &x = a.constants[i], &y = b.constants[i];
    if (x.id != y.id || x.incumbent != y.incumbent || x.incumbent_witness != y.incumbent_witness)
      return fmt::format("constants[{}]", i);
  }
  return {};
}

// "shard 3's part", "shards 1, 3's parts"
std::string shards_phrase(const std::set<std::size_t>& shards) {
  return fmt::format("{} {}'s part{}", shards.size() == 1 ? "shard" : "shards", fmt::join(shards, ", "),
                     shards.size() == 1 ? "" : "s");
}

struct Located {
  const PieceResult* result;
  std::size_t part;  // index into the part files
};

// Each piece 0..M-1 of every constant present exactly once; `found[c][j]` the parts holding it.
void require_every_piece_once(const std::vector<ConstantId>& ids, const std::vector<std::vector<std::vector<Located>>>& found,
                              const std::vector<ShardPart>& parts, const std::vector<std::filesystem::path>& files) {
  const std::size_t n = parts.front().job.shards;
  for (std::size_t c = 0; c < ids.size(); ++c) {
    std::vector<std::size_t> missing;
    std::set<std::size_t> missing_shards;
    for (std::size_t j = 0; j < found[c].size(); ++j) {
      if (found[c][j].size() > 1) {
        std::vector<std::string> holders;
        for (const Located& l : found[c][j]) holders.push_back(fmt::format("{} (shard {})", files[l.part].string(), parts[l.part].job.shard));
        throw InputError({"merge"}, fmt::format("{}: piece {} is in {} parts: {}; give each shard's part once", to_string(ids[c]), j,
                                                found[c][j].size(), fmt::join(holders, ", ")));
      }
      if (found[c][j].empty()) missing.push_back(j), missing_shards.insert(j % n);
    }
    if (!missing.empty())
      throw InputError({"merge"}, fmt::format("{}: piece{} {} missing ({})", to_string(ids[c]), missing.size() == 1 ? "" : "s",
                                              fmt::join(missing, ", "), shards_phrase(missing_shards)));
  }
}

// The objective's enclosure at a recorded point, which must lie in the problem's domain: nothing a
// part or a job says of a witness's value is taken, only the point.
std::optional<bnb::Witness> witness_at(const ConstantProblem& p, const std::vector<double>& point) {
  if (point.size() != p.domain.size()) return std::nullopt;
  for (std::size_t i = 0; i < point.size(); ++i)
    if (!p.domain[i].contains(point[i])) return std::nullopt;
  RoundingScope rounding;
  bnb::Witness w = p.objective->witness(point);
  if (!w.valid) return std::nullopt;
  w.point = point;  // the checker evaluates the witness at the recorded point
  return w;
}

// The pieces' searches as one over the whole domain, in the objective's terms as the whole
// search would report it (minimize(): lower the proven bound, upper the witness's value).
bnb::Result merged_result(const ConstantProblem& p, const PlanTree& plan, const ShardConstant& shared,
                          const std::vector<Located>& pieces, const std::vector<std::filesystem::path>& files, double gap) {
  const bool minimizing = p.sense() == Sense::kInfimum;
  bnb::Result m;
  // Both sides start from nothing: the proven one as the extreme of no leaf, the attained one as
  // no witness.
  m.lower = m.upper = minimizing ? INFINITY : -INFINITY;
  std::vector<bnb::Cover> covers;
  std::vector<const std::vector<double>*> candidates{&shared.incumbent_witness};
  for (std::size_t j = 0; j < pieces.size(); ++j) {
    const bnb::Result& r = pieces[j].result->result;
    bnb::Cover cover = r.cover;
    cover.domain = plan.pieces[j];
    cover.minimizing = minimizing;
    try {
      bnb::for_each_leaf(cover, [](const bnb::Box&, double) {});
    } catch (const std::invalid_argument& e) {
      throw InputError({files[pieces[j].part].string(), 0, 0, fmt::format("{} piece {}", to_string(p.id), j)},
                       std::string("its cover is not a bisection tree of the piece: ") + e.what());
    }
    covers.push_back(std::move(cover));
    // The proven side: every leaf's bound, whatever the part claims for the piece.
    for (const double b : covers.back().leaf_bound) {
      if (minimizing)
        m.lower = std::fmin(m.lower, b);
      else
        m.upper = std::fmax(m.upper, b);
    }
    candidates.push_back(&r.witness);
    m.boxes += r.boxes;
    m.seconds += r.seconds;
  }
  for (const std::vector<double>* point : candidates) {
    const auto w = witness_at(p, *point);
    if (!w) continue;
    const bool better = minimizing ? w->value.upper() < m.upper : w->value.lower() > m.lower;
    if (!better) continue;
    (minimizing ? m.upper : m.lower) = minimizing ? w->value.upper() : w->value.lower();
    m.witness = w->point;
    m.witness_parameters = w->parameters;
  }
  if (m.witness.empty()) m.witness = bnb::midpoint(p.domain);  // no feasible witness: as the search reports it
  const double absolute_gap = detail::engine_options({}, "").absolute_gap;
  m.status = bnb::relative_gap(m.lower, m.upper) <= gap || m.upper - m.lower <= absolute_gap ? bnb::Status::kGapReached
                                                                                             : bnb::Status::kBudgetExhausted;
  m.cover = graft(plan, covers, minimizing);
  return m;
}

}  // namespace

MergedShards merge_parts(const std::vector<std::filesystem::path>& files, const ModelLoader& load, int threads) {
  if (files.empty()) throw InputError({"merge"}, "no parts given");
  std::vector<ShardPart> parts;
  for (const auto& f : files) parts.push_back(ShardFile::read_part(f));
  const ShardJob& plan = parts.front().job;
  for (std::size_t i = 1; i < parts.size(); ++i)
    if (const std::string field = plan_difference(plan, parts[i].job); !field.empty())
      throw InputError({files[i].string(), 0, 0, "field `" + field + "`"},
                       "not of the same plan as " + files.front().string() + ": merge the parts of one plan-shards run");
  JobInputs in = load_job_inputs(plan, files.front(), load);
  const std::vector<ConstantId> ids = sharded_constants(in.robot);
  std::vector<ConstantId> planned;
  for (const ShardConstant& c : plan.constants) planned.push_back(c.id);
  if (planned != ids)
    throw InputError({files.front().string(), 0, 0, "field `constants`"},
                     fmt::format("the plan searches {}, the conditions need {}", fmt::join(names_of(planned), ", "),
                                 fmt::join(names_of(ids), ", ")));

  std::vector<std::vector<std::vector<Located>>> found(ids.size(), std::vector<std::vector<Located>>(plan.pieces));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (const PieceResult& r : parts[i].results) {
      const auto c = static_cast<std::size_t>(std::find(ids.begin(), ids.end(), r.id) - ids.begin());
      const auto assigned = [&] {
        const auto& pieces = parts[i].job.constants[c].pieces;
        return std::find(pieces.begin(), pieces.end(), r.piece) != pieces.end();
      };
      if (c == ids.size() || !assigned())
        throw InputError({files[i].string(), 0, 0, "field `results`"},
                         fmt::format("{} piece {} is not one its job assigns", to_string(r.id), r.piece));
      found[c][r.piece].push_back({&r, i});
    }
  }
  require_every_piece_once(ids, found, parts, files);

  std::vector<CertifiedConstant> proven;
  for (std::size_t c = 0; c < ids.size(); ++c) {
    const ConstantProblem p = constant_problem(in.robot, ids[c]);
    std::vector<Located> pieces;
    for (const auto& holders : found[c]) pieces.push_back(holders.front());
    const bnb::Result merged =
        merged_result(p, plan_of(p, plan.pieces, files.front()), plan.constants[c], pieces, files, plan.relative_gap);
    proven.push_back(constant_of_result(in.robot, p, merged));
  }
  const ConstantsOptions options{.relative_gap = plan.relative_gap, .max_boxes = plan.max_boxes, .threads = threads};
  GainsVerdict verdict = certify_gains(in.robot, in.gains, options, proven, 0);
  return {std::move(in.robot), std::move(in.gains), std::move(verdict), plan.max_boxes, plan.relative_gap};
}

}  // namespace fbv::shard
