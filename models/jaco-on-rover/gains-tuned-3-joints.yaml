# Gains for the Jaco 2 on the rover with joints 1-3 active (model-3-joints.yaml): alpha 0.705 and
# K_I 42.5 I are what tune chooses there at this budget; K_P and K_D 10% above (46), (47). Made by
#   fbverify tune models/jaco-on-rover/model-3-joints.yaml --alpha 0.705 --ki 42.5 --time-limit 0 --max-boxes 2000 --out ... (scripts/proofs.sh)
# Suggested by fbverify 0.2.0 tune: alpha as given, K_I as given; K_P and K_D 10% above the proven
# lower bounds lambda_min(K_P) > 120.542 and lambda_min(K_D) > 20.2244 (all x identity).
# Check with: fbverify --certify models/jaco-on-rover/gains-tuned-3-joints.yaml
model: model-3-joints.yaml
alpha: 0.705
K_P: 133
K_I: 42.5
K_D: 22.3
