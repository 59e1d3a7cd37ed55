# The certified gains nearest to the paper's eq. (62) on model-small-passive.yaml: the same alpha
# (0.5) and K_I (25 I); K_P and K_D 10% above the proven bounds of (46), (47). Made by
#   fbverify tune models/rover/model-small-passive.yaml --alpha 0.5 --ki 25 --time-limit 0 --max-boxes 2000 --out ... (scripts/proofs.sh)
# Suggested by fbverify 0.2.0 tune: alpha as given, K_I as given; K_P and K_D 10% above the proven
# lower bounds lambda_min(K_P) > 72.0495 and lambda_min(K_D) > 13.2208 (all x identity).
# Check with: fbverify --certify models/rover/gains-paper-tuned.yaml
model: model-small-passive.yaml
alpha: 0.5
K_P: 79.3
K_I: 25
K_D: 14.6
