# Hand-made seed: fbverify gains with alpha, a joint order, a full matrix and an expression.
alpha: 0.5
joints: [q_B, q_A]
K_P: [[120, 1.5], [1.5, "100 + 1/3"]]
K_I: [25, 25]
K_D: 16
