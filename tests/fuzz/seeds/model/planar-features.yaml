# Hand-made seed: the planar URDF with every model-file feature the shipped models leave out.
urdf: planar.urdf
name: planar-features
passive:
  - {name: y_r, type: prismatic, axis: [0, 1, 0], range: [-0.25, "1/4"]}
  - {name: q_R, type: revolute, axis: [0, 0, 1], range: ["-pi/4", "pi/4"]}
active:
  - {name: q_A, range: [-1, 1]}
locked: {q_B: "pi/6"}
gravity: [0, -9.81, 0]
preload: {cancel_weight: [y_r]}
parameters:
  k: [120, 130]
  b: 56.2
link_override:
  B: {mass: 2.5, com: [0.1, 0, 0], inertia: {ixx: 0.1, iyy: 0.1, izz: 0.1, ixy: 0.01}}
payload:
  link: A
  mass: [0, 1.5]
  com: [[0.1, 0.2], 0, [-0.01, 0.01]]
  inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}
suspension:
  stiffness:
    - ["2*k + abs(y_r)", "0.1*sin(q_R)"]
    - ["0.1*sin(q_R)", "k*exp(-q_R^2) + sqrt(1 + y_r^2) - log(2 + cos(q_R)) + tan(q_R/4)"]
  damping:
    - ["2*b", "0"]
    - ["0", "b*(1 - 0.5*q_R^2)"]
