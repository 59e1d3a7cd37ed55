# Hand-made seed: ROS 2 parameters for the planar model, a pid_controller and its modifiers.
controller_manager:
  ros__parameters:
    arm_pid:
      type: pid_controller/PidController
arm_pid:
  ros__parameters:
    command_interface: effort
    gains:
      q_A: {p: 100.0, i: 10.0, d: 20.0, i_clamp_min: -5.0, i_clamp_max: 5.0, antiwindup: false}
      q_B: {p: 90.0, i: 9.0, d: 18.0, i_clamp: 4.0, u_clamp_max: .inf, angle_wraparound: false}
