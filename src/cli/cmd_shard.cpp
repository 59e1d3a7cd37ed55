// fbverify plan-shards GAINS, run-shard JOB, merge PART...: one certification across many batch
// workers (docs/scale-out.md; fbv/shard/shards.hpp).
#include <fmt/format.h>

#include <iostream>
#include <limits>

#include "cli/commands.hpp"
#include "fbv/exit_codes.hpp"
#include "fbv/shard/shards.hpp"

namespace fbv::cli {
namespace {

struct PlanArgs {
  std::string gains, model, out;
  std::size_t shards = 1, pieces = 0;
  std::size_t max_boxes = ConstantsOptions{}.max_boxes;
  double gap = 1e-3;
  bool assume_integral = false;
};

struct RunArgs {
  std::string job, out;
  int threads = 0;
};

struct MergeArgs {
  std::vector<std::string> parts;
  VerdictOutputs out;
  int threads = 0;
};

int plan(const PlanArgs& a) {
  const RobotModel robot = load_model(model_of_gains(a.gains, a.model));
  const Gains gains = load_gains(a.gains, robot, {.assume_integral = a.assume_integral});
  require_suspension(robot);
  const auto files = shard::plan_shards(robot, gains, {a.shards, a.pieces, a.max_boxes, a.gap}, a.out);
  for (const auto& f : files) std::cout << f.string() << "\n";
  return exit_code::kSuccess;
}

int run(const RunArgs& a) {
  const shard::ShardPart part = shard::run_shard(a.job, a.out, load_model, a.threads);
  std::size_t boxes = 0;
  for (const auto& r : part.results) boxes += r.result.boxes;
  std::cout << fmt::format("shard {} of {}: {} pieces searched, {} boxes; wrote {}\n", part.job.shard, part.job.shards,
                           part.results.size(), boxes, a.out);
  return exit_code::kSuccess;
}

int merge(const MergeArgs& a) {
  check_verdict_outputs(a.out);
  const std::vector<std::filesystem::path> files(a.parts.begin(), a.parts.end());
  const shard::MergedShards m = shard::merge_parts(files, load_model, a.threads);
  return write_verdict_outputs(m.verdict, m.gains, m.robot, {m.relative_gap, 0, m.max_boxes, 0}, a.out);
}

CLI::Validator whole(std::uint64_t min, const std::string& what) {
  return whole_number(min, std::numeric_limits<std::size_t>::max(), what);
}

}  // namespace

void register_shard(CLI::App& app, CommandRunner& runner) {
  static PlanArgs p;
  auto* planner = app.add_subcommand("plan-shards", "split the search of a certification into jobs for N batch workers");
  planner->add_option("gains", p.gains, "gains file")->required();
  planner->add_option("--model", p.model, "model file (default: the gains file's `model:`)");
  planner->add_option("--shards", p.shards, "number of workers N (one job file each)")->required()->check(whole(1, "workers"));
  planner->add_option("--pieces", p.pieces, "pieces per constant M (default 4 N; at least N)")->check(whole(1, "pieces per constant"));
  planner->add_option("--max-boxes", p.max_boxes,
                      fmt::format("boxes per constant, shared by its pieces (default {})", p.max_boxes))
      ->check(whole(1, "boxes per constant"));
  planner->add_option("--gap", p.gap, fmt::format("target relative gap per constant (default {:g})", p.gap))
      ->check(positive_number("a relative gap"));
  planner->add_flag("--assume-integral", p.assume_integral,
                    "where a ROS file clamps the integral term to 0 (a PD runs), certify the PID of its `i:` values instead");
  planner->add_option("--out", p.out, "folder for the job files shard-<i>.json (created if missing)")->required();
  planner->callback([&runner] { runner = [] { return guarded([] { return plan(p); }); }; });

  static RunArgs r;
  auto* worker = app.add_subcommand("run-shard", "search the pieces a job file assigns and write its part");
  worker->add_option("job", r.job, "job file (from plan-shards)")->required();
  worker->add_option("--out", r.out, "part file to write")->required();
  worker->add_option("--threads", r.threads, "worker threads (default: all cores)")
      ->check(whole_number(0, std::numeric_limits<int>::max(), "worker threads; 0: all cores"));
  worker->callback([&runner] { runner = [] { return guarded([] { return run(r); }); }; });

  static MergeArgs m;
  auto* merger = app.add_subcommand("merge", "merge the parts of every shard into the verdict and certificate of --certify");
  merger->add_option("parts", m.parts, "part files (from run-shard), one per shard")->required();
  add_verdict_output_options(merger, m.out);
  merger->add_option("--threads", m.threads, "worker threads for the minima over the k_x ball (default: all cores)")
      ->check(whole_number(0, std::numeric_limits<int>::max(), "worker threads; 0: all cores"));
  merger->callback([&runner] { runner = [] { return guarded([] { return merge(m); }); }; });
}

}  // namespace fbv::cli
