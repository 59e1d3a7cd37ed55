# The rover of model-small-passive.yaml (|pitch|, |roll| <= 0.1 rad, |z| <= 5 cm, the domain on
# which models/rover/gains-certified.yaml certifies) carrying a payload at the wrist.
urdf: robot_controlsim_v3.urdf

# Virtual joints above the URDF root link (link_chassis), outer to inner: the chassis moves
# up/down and its orientation is Ry(pitch) * Rx(roll), as in the authors' floating-base reduction.
passive:
  - {name: z,     type: prismatic, axis: [0, 0, 1], range: [-0.05, 0.05]} # m, from rest
  - {name: pitch, type: revolute,  axis: [0, 1, 0], range: [-0.1, 0.1]}   # rad
  - {name: roll,  type: revolute,  axis: [1, 0, 0], range: [-0.1, 0.1]}   # rad

active: [Joint_1, Joint_2, Joint_3]   # ranges from the URDF limits
locked: {Joint_4: 0}

gravity: [0, 0, -9.81]
# The springs are pre-compressed to carry the static weight: z is measured from that rest
# position, so the constant weight term of g along z is removed (docs/method.md, "Preload").
preload: {cancel_weight: [z]}

suspension:
  file: suspension_8legs.yaml
  coordinates: {z: z, qRoll: roll, qPitch: pitch}   # the file's names -> passive joints

# Any payload of 0 to 2.4 kg held at the wrist link Link_4 (rigidly on Link_3's body since
# Joint_4 is locked). Its COM box is +-1 cm around the point (0.042, -0.0365, 0) m of the Link_4
# frame implied by the original authors' 1.2 and 2.4 kg variants (model-payload-1.2kg.yaml);
# its inertia about its COM is that of any mass within 6 cm of its COM (principal moments in
# [0, m 0.06^2] = [0, 0.00864] kg m^2 at 2.4 kg; the authors' 2.4 kg data imply a payload tensor
# with principal moments 0.0070, 0.0067 and -0.0003 kg m^2: not physical, see the variants).
payload:
  link: Link_4
  mass: [0, 2.4]                                            # kg
  com: [[0.032, 0.052], [-0.0465, -0.0265], [-0.01, 0.01]]  # m, Link_4 frame
  inertia: {radius: 0.06}                                   # m
