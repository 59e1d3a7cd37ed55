# The paper's Section VI rover (Begin, Poon, Hunter, RA-L 2021): an 8-legged tracked
# agricultural rover with a 4-joint arm; the case study locks the wrist (Joint_4).
# URDF and suspension are the original authors' data (unchanged).
urdf: robot_controlsim_v3.urdf

# Virtual joints above the URDF root link (link_chassis), outer to inner: the chassis moves
# up/down and its orientation is Ry(pitch) * Rx(roll), as in the authors' floating-base reduction.
passive:
  - {name: z,     type: prismatic, axis: [0, 0, 1], range: [-0.1, 0.1]}   # m, from rest
  - {name: pitch, type: revolute,  axis: [0, 1, 0], range: [-0.5, 0.5]}   # rad
  - {name: roll,  type: revolute,  axis: [1, 0, 0], range: [-0.5, 0.5]}   # rad

active: [Joint_1, Joint_2, Joint_3]   # ranges from the URDF limits
locked: {Joint_4: 0}

gravity: [0, 0, -9.81]
# The springs are pre-compressed to carry the static weight: z is measured from that rest
# position, so the constant weight term of g along z is removed (docs/method.md, "Preload").
preload: {cancel_weight: [z]}

suspension:
  file: suspension_8legs.yaml
  coordinates: {z: z, qRoll: roll, qPitch: pitch}   # the file's names -> passive joints
