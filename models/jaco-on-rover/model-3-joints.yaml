# model.yaml with only the Jaco's joints 1-3 active (the rover's own arm has three active
# joints): the wrist joints 4-6 are locked at 0, the fingers open. Everything else as model.yaml.
urdf: kinova-jaco2-j2n6s300.urdf

# The rover's chassis: the <inertial> of link_chassis in ../rover/robot_controlsim_v3.urdf, as
# given there. Its frame is the rover model's pivot (docs/model-format.md, "Mounting an arm").
base:
  mass: 24.5
  com: [0.0052, -0.0009, 0.0050]
  inertia: {ixx: 0.729, iyy: 0.4254, izz: 1.008, ixy: 0.0029, ixz: -0.0160, iyz: 0.0028}
# On the chassis's top at the height of the rover's own arm mount (0.196 m), but centred above the
# pivot, upright (z along joint 1's axis): at the rover arm's place, 0.19 m forward, the Jaco's
# weight pitches the base so far that equilibria reach the passive domain's edge (README.md).
mount: {xyz: [0, 0, 0.196], rpy: [0, 0, 0]}

# The rover's small passive domain (../rover/model-small-passive.yaml), pitch and roll widened
# from 0.1 to 0.125 rad: the heavier arm's equilibria reach 0.1 (README.md).
passive:
  - {name: z,     type: prismatic, axis: [0, 0, 1], range: [-0.05, 0.05]} # m, from rest
  - {name: pitch, type: revolute,  axis: [0, 1, 0], range: [-0.125, 0.125]} # rad
  - {name: roll,  type: revolute,  axis: [1, 0, 0], range: [-0.125, 0.125]} # rad

# Shoulder and elbow within 0.5 rad of upright, as in model.yaml; joint 1 is continuous: [-pi, pi].
active:
  - j2n6s300_joint_1
  - {name: j2n6s300_joint_2, range: [-0.5, 0.5]}
  - {name: j2n6s300_joint_3, range: [-0.5, 0.5]}
locked:
  {j2n6s300_joint_4: 0, j2n6s300_joint_5: 0, j2n6s300_joint_6: 0,
   j2n6s300_joint_finger_1: 0, j2n6s300_joint_finger_2: 0, j2n6s300_joint_finger_3: 0}

gravity: [0, 0, -9.81]
# As for the rover: the springs carry the static weight (now the Jaco's and the chassis's).
preload: {cancel_weight: [z]}

suspension:
  file: ../rover/suspension_8legs.yaml
  coordinates: {z: z, qRoll: roll, qPitch: pitch}   # the file's names -> passive joints
