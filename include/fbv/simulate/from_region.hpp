// `fbverify simulate GAINS --from-region N` as one call: the region's states sampled, each
// simulated and checked (region_check.hpp), and what the command reports of them: per slice
// the counts and the extremes, the worst trajectory, every counterexample; and its JSON.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fbv/simulate/region_check.hpp"

namespace fbv {

struct SliceSummary {
  Slice slice = Slice::kActiveRest;
  int samples = 0, converged = 0, counterexamples = 0;
  double max_relative_increase = 0, max_step_increase = 0, max_final_fraction = 0;
  double max_final_position_error = 0, max_final_velocity = 0;
};

struct FromRegionOptions {
  int samples = 0;
  std::uint64_t seed = 1;
  double level = 0;  // > 0: sample the sublevel set at this level instead of the sound level
  RegionCheckOptions check;
};

struct FromRegionCheck {
  RegionResult region;
  SamplingRegion sampled;
  // false: nothing was sampled, because the region is not proven and no --level asks for it.
  bool checked = false;
  Eigen::VectorXd target, base_equilibrium;  // x_a,d and x_p* of the sampled states
  std::vector<RegionTrajectory> trajectories;  // in sample order
  std::array<SliceSummary, 2> slices;         // active-rest, passive-rest
  std::size_t worst = 0;  // the trajectory whose V(t > 0) came closest to V(0), if there is one
  std::vector<std::size_t> counterexamples;   // indices into trajectories
};

// Simulates in MuJoCo only when there is something to check. Throws InputError naming
// `region_source` when the region is for another alpha than the controller's.
FromRegionCheck check_from_region(const RobotModel& robot, const PidController& controller,
                                  const RegionResult& region, const std::string& region_source,
                                  const FromRegionOptions& options);

// `simulate --from-region --json`: keys model, gains, alpha, region, checked, and when checked
// target, base_equilibrium, samples, seed, duration, time_step, tolerance, slices, worst,
// counterexamples (docs/cli.md).
nlohmann::json from_region_json(const RobotModel& robot, const std::string& gains_file, const PidController& controller,
                                const FromRegionCheck& c, const FromRegionOptions& options);

}  // namespace fbv
