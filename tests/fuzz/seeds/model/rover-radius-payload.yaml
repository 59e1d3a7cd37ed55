# Hand-made seed: the rover with a suspension file whose coordinates are renamed, and a payload
# bounded by a radius.
urdf: robot_controlsim_v3.urdf
passive:
  - {name: z, type: prismatic, axis: [0, 0, 1], range: [-0.05, 0.05]}
  - {name: pitch, type: revolute, axis: [0, 1, 0], range: [-0.1, 0.1]}
  - {name: roll, type: revolute, axis: [1, 0, 0], range: [-0.1, 0.1]}
active: [Joint_1, Joint_2, Joint_3]
locked: {Joint_4: 0}
gravity: [0, 0, -9.81]
preload: {cancel_weight: [z]}
payload: {link: Link_4, mass: [0, 2.4], com: [0.04, 0, 0], inertia: {radius: 0.06}}
suspension:
  file: suspension_8legs.yaml
  coordinates: {qRoll: roll, qPitch: pitch}
