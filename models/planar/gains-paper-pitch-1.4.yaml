# The paper's gains for the planar manipulator, Table I (alpha = 0.8, K_I = 45 I, K_P = 161.3 I,
# K_D = 47.3 I), on the variant model-pitch-1.4.yaml, where k_x is proven (see README.md).
model: model-pitch-1.4.yaml
alpha: 0.8
K_P: 161.3
K_I: 45
K_D: 47.3
