# The planar mobile manipulator of model.yaml with the pitch q_R limited to |q_R| <= 1.4 rad
# instead of pi/2: the largest one-decimal range on which k_x is proven (see README.md). Near
# +-pi/2 the polynomial spring (65) has almost no stiffness, so equilibria reach the edge of
# that domain and k_x (29) cannot be bounded there.
# Otherwise the paper's Section IV planar mobile manipulator (Table I, Appendix I).
urdf: planar.urdf

passive:
  - {name: y_r, type: prismatic, axis: [0, 1, 0], range: [-0.5, 0.5]}     # R's COM height, m
  - {name: q_R, type: revolute,  axis: [0, 0, 1], range: [-1.4, 1.4]}     # R's pitch, rad
active: [q_A, q_B]   # continuous joints: domain [-pi, pi]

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
