# The rover of model-small-passive.yaml with the original authors' 2.4 kg-payload variant of the
# wrist link: their Link_4 inertial data (docs/method.md, "The two case studies") REPLACES
# the URDF's (a link_override, not a payload: the authors gave the loaded link, not the load;
# their data imply a payload inertia that is not positive semi-definite, so it cannot be written
# as a physical payload added to the URDF's Link_4).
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

link_override:
  Link_4:
    mass: 2.61392146591                                         # kg (URDF: 0.213921465907275)
    com: [0.041204457317574876, -0.03172680983365445, 1.070610369499487e-06]   # m, Link_4 frame
    inertia: {ixx: 0.0032503090335800106, ixy: 0.003676677826238065, ixz: -2.22685486617804e-08,
              iyy: 0.004263274193382185, iyz: 1.83334792134304e-09, izz: 0.007492045361023421}   # about the COM
