# The paper's gains for the rover, eq. (62): alpha = 0.5, K_I = 25 I, K_P = 70.4 I, K_D = 13.5 I.
model: model-small-passive.yaml
alpha: 0.5
K_P: 70.4
K_I: 25
K_D: 13.5
