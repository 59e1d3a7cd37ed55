# The paper's Section VI gains for the rover with the wrist locked (alpha = 0.5, K_I = 25 I).
model: ../../../models/rover/model.yaml
alpha: 0.5
K_P: 70.369
K_I: [25, 25, 25]
K_D: [[13, 0, 0], [0, 13, 0], [0, 0, 13]]
