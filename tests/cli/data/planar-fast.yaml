# Test model: the planar manipulator of models/planar/model-pitch-1.4.yaml with both arm joints
# limited to [-0.5, 0.5] rad, so that every constant is tight within a fraction of a second and
# the tune -> certify round trip runs fast and deterministically enough for the test suite.
urdf: ../../../models/planar/planar.urdf

passive:
  - {name: y_r, type: prismatic, axis: [0, 1, 0], range: [-0.5, 0.5]}     # R's COM height, m
  - {name: q_R, type: revolute,  axis: [0, 0, 1], range: [-1.4, 1.4]}     # R's pitch, rad
active:
  - {name: q_A, range: [-0.5, 0.5]}
  - {name: q_B, range: [-0.5, 0.5]}

gravity: [0, -9.81, 0]
# The spring pre-compression cancels the total weight (Appendix II): g_1 = 0.
preload: {cancel_weight: [y_r]}

parameters:
  k: 124.7   # shock absorber stiffness, N/m
  b: 56.2    # shock absorber damping, N s/m
  L: 2.01    # distance between the absorbers, m

# Appendix I: K_11 = 2 a_1, K_22 = a_25/2 (1 - 0.6369 q_R^2 + 0.0939 q_R^4) (the polynomial (65)
# of the spring torque (64)), B_11 = 2 a_2, B_22 = a_26/2 cos(q_R)^2, with a_1 = k, a_2 = b,
# a_25 = k L^2, a_26 = b L^2.
suspension:
  stiffness:
    - ["2*k", "0"]
    - ["0", "k*L^2/2 * (1 - 0.6369*q_R^2 + 0.0939*q_R^4)"]
  damping:
    - ["2*b", "0"]
    - ["0", "b*L^2/2 * cos(q_R)^2"]
