#include <algorithm>
#include <stdexcept>
#include <string>

#include "fbv/conditions/certificate.hpp"
#include "fbv/io/input_error.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/shard/plan_tree.hpp"
#include "fbv/shard/shards.hpp"
#include "fbv/version.hpp"

namespace fbv::shard {

std::vector<ConstantId> sharded_constants(const RobotModel& robot) {
  std::vector<ConstantId> ids;
  for (const ConstantId id : constants_the_conditions_use()) {
    const ConstantInfo& info = info_of(id);
    const bool of_the_suspension = info.family == ConstantFamily::kSuspension || info.family == ConstantFamily::kEquilibrium;
    if (info.domain == ConstantDomain::kKxBall || (robot.n_passive == 0 && of_the_suspension)) continue;
    ids.push_back(id);
  }
  return ids;
}

PlanTree plan_of(const ConstantProblem& p, std::size_t pieces, const std::filesystem::path& file) {
  try {
    return plan_tree(p.domain, pieces);
  } catch (const std::invalid_argument&) {
    throw InputError({file.string()}, std::string("the domain of ") + to_string(p.id) + " cannot be cut into " +
                                          std::to_string(pieces) + " pieces: plan fewer (--pieces)");
  }
}

std::vector<std::filesystem::path> plan_shards(const RobotModel& robot, const Gains& gains, const PlanOptions& options,
                                               const std::filesystem::path& out_dir) {
  const std::size_t n = options.shards;
  const std::size_t m = options.pieces == 0 ? 4 * n : options.pieces;
  if (n == 0) throw InputError({"--shards"}, "at least one shard");
  if (m < n) throw InputError({"--pieces"}, "at least one piece per shard: --pieces must be >= --shards");
  ShardJob job;
  job.tool_version = kVersion;
  job.model = std::filesystem::absolute(robot.model_file).lexically_normal();
  job.gains = std::filesystem::absolute(gains.file).lexically_normal();
  for (const auto& [relative, file] : certified_inputs(robot, gains, "."))
    job.input_sha256.emplace_back(std::filesystem::absolute(file).lexically_normal(), sha256_of_file(file));
  job.assume_integral = gains.assume_integral;
  job.shards = n;
  job.pieces = m;
  job.max_boxes = options.max_boxes;
  job.max_boxes_per_piece = std::max<std::size_t>(1, options.max_boxes / m);
  job.relative_gap = options.relative_gap;
  for (const ConstantId id : sharded_constants(robot)) {
    const ConstantProblem p = constant_problem(robot, id);
    plan_of(p, m, robot.model_file);  // refused here rather than by every worker
    const ConstantsOptions cheap{.relative_gap = options.relative_gap, .max_boxes = options.incumbent_boxes};
    const bnb::Result r = detail::search(p, p.domain, detail::engine_options(cheap, to_string(id)));
    job.constants.push_back({id, r.witness, p.sense() == Sense::kSupremum ? r.lower : r.upper, {}});
  }
  create_output_folder(out_dir, "shard jobs folder");
  std::vector<std::filesystem::path> files;
  for (std::size_t i = 0; i < n; ++i) {
    job.shard = i;
    for (ShardConstant& c : job.constants) {
      c.pieces.clear();
      for (std::size_t j = i; j < m; j += n) c.pieces.push_back(j);
    }
    files.push_back(out_dir / ("shard-" + std::to_string(i) + ".json"));
    ShardFile::write(job, files.back());
  }
  return files;
}

}  // namespace fbv::shard
