// The figures of one move (`fbverify govern --to Q --figures DIR`, docs/planning.md):
//   W.svg         log10(W / level) along the governed move and along the plain step to the same
//                 target; the proven region is below 0;
//   schedule.svg  the set point the governor holds and the joints following it, beside the
//                 joints under the plain step.
// Each with the CSV behind it (W.csv, schedule.csv).
#pragma once

#include <filesystem>
#include <string>

#include "fbv/govern/cross_check.hpp"

namespace fbv {

std::string lyapunov_figure(const RobotModel& robot, const MoveComparison& m, const std::string& title);
std::string schedule_figure(const RobotModel& robot, const MoveComparison& m, const std::string& title);
// Creates `folder` if missing; throws InputError when a file cannot be written.
void write_move_figures(const std::filesystem::path& folder, const RobotModel& robot, const MoveComparison& m,
                        const std::string& title);

}  // namespace fbv
