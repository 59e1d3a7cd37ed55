# A ROS 2 (ros2_control) configuration of the rover arm: the type comes from the
# controller_manager, the gains from the controller's own parameters.
controller_manager:
  ros__parameters:
    update_rate: 500
    arm_controller:
      type: joint_trajectory_controller/JointTrajectoryController
    joint_state_broadcaster:
      type: joint_state_broadcaster/JointStateBroadcaster

arm_controller:
  ros__parameters:
    joints: [Joint_1, Joint_2, Joint_3]
    command_interfaces: [effort]
    state_interfaces: [position, velocity]
    gains:
      Joint_1: {p: 70.369, i: 25.0, d: 13.0, i_clamp: 5.0}
      Joint_2: {p: 70.369, i: 25.0, d: 13.0, i_clamp: 5.0}
      Joint_3: {p: 70.369, i: 25.0, d: 13.0, i_clamp: 5.0}
