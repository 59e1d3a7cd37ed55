// A certification split across batch workers (docs/scale-out.md): plan_shards cuts each searched
// constant's domain into pieces and writes one job per worker, run_shard searches a job's pieces
// and writes its part, merge_parts grafts the parts' covers into whole covers and hands the
// constants to certify_gains as already proven. Nothing a file says is trusted that can be
// re-derived: the pieces come from the model and M, the inputs are checked against their hashes,
// the witnesses are re-evaluated, and the merged certificate is replayed by `fbverify check`.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "fbv/certify/sweep.hpp"
#include "fbv/shard/plan_tree.hpp"
#include "fbv/shard/shard_file.hpp"

namespace fbv::shard {

// How the command line loads a model file (its warnings printed, `--strict` honoured).
using ModelLoader = std::function<RobotModel(const std::filesystem::path&)>;

// The constants a plan splits: those the conditions use but the two minima over the k_x ball,
// which need the merged k_x as their radius and which merge_parts searches itself.
std::vector<ConstantId> sharded_constants(const RobotModel& robot);

// The plan tree of a constant's problem: an InputError naming `file` when its domain cannot be
// cut into that many pieces.
PlanTree plan_of(const ConstantProblem& problem, std::size_t pieces, const std::filesystem::path& file);

struct PlanOptions {
  std::size_t shards = 1;
  std::size_t pieces = 0;  // per constant; 0: 4 per shard; at least `shards`
  std::size_t max_boxes = ConstantsOptions{}.max_boxes;  // per constant, shared by its pieces
  double relative_gap = 1e-3;
  std::size_t incumbent_boxes = 64;  // the cheap search for each constant's shared incumbent
};
// Writes out_dir/shard-<i>.json for i in 0..shards-1 (out_dir is created) and returns their
// paths. Piece j of every constant goes to shard j mod N. Throws InputError for an impossible plan.
std::vector<std::filesystem::path> plan_shards(const RobotModel& robot, const Gains& gains, const PlanOptions& options,
                                               const std::filesystem::path& out_dir);

// The model and gains a job (or part) was planned on, after its inputs' hashes are checked
// (an InputError naming the file whose SHA-256 differs, before anything is loaded) and the files
// the loaders read are checked to be exactly those the job hashes.
struct JobInputs {
  RobotModel robot;
  Gains gains;
};
JobInputs load_job_inputs(const ShardJob& job, const std::filesystem::path& job_file, const ModelLoader& load);

// Searches every piece the job assigns, each on its box with the per-piece budget, no time limit
// and the job's incumbent: the same job gives the same part on any machine and thread count
// (seconds aside). Writes the part to part_file and returns it.
ShardPart run_shard(const std::filesystem::path& job_file, const std::filesystem::path& part_file, const ModelLoader& load,
                    int threads = 0);

struct MergedShards {
  RobotModel robot;
  Gains gains;
  GainsVerdict verdict;
  std::size_t max_boxes = 0;
  double relative_gap = 0;
};
// Refuses (InputError) parts of different plans, and a plan whose pieces are not each present
// exactly once ("k_g: pieces 3, 7 missing (shard 3's part)"); merges each constant's pieces and
// finishes it as the whole search would (constant_of_result), then certifies the gains on them.
MergedShards merge_parts(const std::vector<std::filesystem::path>& part_files, const ModelLoader& load, int threads = 0);

}  // namespace fbv::shard
