// The governor's schedule as a file (`fbverify govern --out`), by extension:
//   .json  shaped as trajectory_msgs/JointTrajectory: joint_names, and points with positions,
//          velocities (0: each set point is held until the next point's time) and
//          time_from_start {sec, nanosec}; the key `fbverify` adds what the schedule is proven
//          against (model, gains, region level) and per point the fraction taken and the proven
//          bound of W after the switch;
//   .csv   t, one column per active joint, fraction, W bound.
// A streaming node must hold each set point (zero-order hold), not interpolate between points:
// the proof is for the held set points (docs/planning.md).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "fbv/govern/reference_governor.hpp"

namespace fbv {

struct ScheduleSource {
  std::string model, gains, region;  // files, as given
};

nlohmann::json schedule_json(const RobotModel& robot, const ReferenceGovernor& governor, const GovernedSchedule& s,
                             const ScheduleSource& source);
std::string schedule_csv(const RobotModel& robot, const GovernedSchedule& s);

// Throws InputError for another extension than .json or .csv, or when the file cannot be written.
void require_schedule_file(const std::filesystem::path& file);
void write_schedule_file(const std::filesystem::path& file, const RobotModel& robot, const ReferenceGovernor& governor,
                         const GovernedSchedule& s, const ScheduleSource& source);

}  // namespace fbv
