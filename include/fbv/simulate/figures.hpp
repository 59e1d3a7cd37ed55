// Figures of a step experiment in the style of the paper's Fig. 6: every move's errors over
// time, overlaid, one colour per coordinate. Drawn from ScenarioResult::trajectory (run with
// keep_every > 0).
#pragma once

#include <string>
#include <vector>

#include "fbv/simulate/experiment.hpp"

namespace fbv {

// The active joints' errors x_a - x_a,d.
std::string joint_error_figure(const RobotModel& robot, const std::vector<Scenario>& scenarios,
                               const std::vector<ScenarioResult>& results, const std::string& title);

// The base angles' errors x_p - x_p* (x_p* the base equilibrium at the target), for the
// revolute passive coordinates; translations (heights) are left out, as in Fig. 6.
std::string base_angle_figure(const RobotModel& robot, const std::vector<ScenarioResult>& results,
                              const std::string& title);

}  // namespace fbv
