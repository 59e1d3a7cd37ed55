// The closed loop the simulate tests run: the planar model on |q_R| <= 1.4 rad under its tuned
// paper gains, the arm's target at the centre of its domain (arm_start).
#pragma once

#include "fbv/gains/gains.hpp"
#include "fbv/simulate/experiment.hpp"
#include "model/test_models.hpp"

namespace fbv::test {

struct PlanarLoop {
  RobotModel robot = load_robot_model(shipped_model("planar/model-pitch-1.4.yaml"));
  PidController controller =
      pid_controller(load_gains(shipped_model("planar/gains-paper-tuned.yaml"), robot), arm_start(robot));
};

}  // namespace fbv::test
