# Gains for the Jaco 2 on the rover with joints 1-6 active (model.yaml): alpha 0.581 and K_I
# 42.4 I are what tune chooses there at this budget; K_P and K_D 10% above (46), (47). Made by
#   fbverify tune models/jaco-on-rover/model.yaml --alpha 0.581 --ki 42.4 --time-limit 0 --max-boxes 30000 --out ... (scripts/proofs.sh)
# Suggested by fbverify 0.2.0 tune: alpha as given, K_I as given; K_P and K_D 10% above the proven
# lower bounds lambda_min(K_P) > 145.951 and lambda_min(K_D) > 16.8262 (all x identity).
# Check with: fbverify --certify models/jaco-on-rover/gains-tuned.yaml
model: model.yaml
alpha: 0.581
K_P: 161
K_I: 42.4
K_D: 18.6
