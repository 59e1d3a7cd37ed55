# Hand-made seed: a ROS 1 trajectory controller for the planar model, in a namespace.
arm:
  trajectory_controller:
    type: effort_controllers/JointTrajectoryController
    joints: [q_A, q_B]
    gains:
      q_A: {p: 100, i: 10, d: 20, i_clamp: 1}
      q_B: {p: 90, i: 9, d: 18, i_clamp_min: -1, i_clamp_max: 1}
