#include "fbv/io/output_file.hpp"
#include "fbv/shard/shards.hpp"

namespace fbv::shard {

ShardPart run_shard(const std::filesystem::path& job_file, const std::filesystem::path& part_file, const ModelLoader& load,
                    int threads) {
  ShardPart part{ShardFile::read_job(job_file), {}};
  const ShardJob& job = part.job;
  require_output_folder_of(part_file);
  const JobInputs in = load_job_inputs(job, job_file, load);
  // No time limit: a box budget alone gives the same part on every machine.
  const ConstantsOptions budget{.relative_gap = job.relative_gap, .max_boxes = job.max_boxes_per_piece, .threads = threads};
  for (const ShardConstant& c : job.constants) {
    const ConstantProblem p = constant_problem(in.robot, c.id);
    const bool minimizing = p.sense() == Sense::kInfimum;
    const PlanTree plan = plan_of(p, job.pieces, job_file);
    const std::vector<double> inherited = inherited_bounds(plan, *p.objective, minimizing);
    for (const std::size_t piece : c.pieces) {
      bnb::Options engine = detail::engine_options(budget, std::string(to_string(c.id)) + " #" + std::to_string(piece));
      engine.incumbent = c.incumbent;
      engine.inherited_bound = inherited[piece];
      part.results.push_back({c.id, piece, detail::search(p, plan.pieces[piece], engine)});
    }
  }
  ShardFile::write(part, part_file);
  return part;
}

}  // namespace fbv::shard
