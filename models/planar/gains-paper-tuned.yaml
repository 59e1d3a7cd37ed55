# The certified gains nearest to the paper's Table I on model-pitch-1.4.yaml: the same alpha (0.8)
# and K_I (45 I); K_P and K_D 10% above the proven bounds of (46), (47). Made by
#   fbverify tune models/planar/model-pitch-1.4.yaml --alpha 0.8 --ki 45 --time-limit 0 --max-boxes 5000 --out ... (scripts/proofs.sh)
# Suggested by fbverify 0.2.0 tune: alpha as given, K_I as given; K_P and K_D 10% above the proven
# lower bounds lambda_min(K_P) > 171.927 and lambda_min(K_D) > 46.8735 (all x identity).
# Check with: fbverify --certify models/planar/gains-paper-tuned.yaml
model: model-pitch-1.4.yaml
alpha: 0.8
K_P: 190
K_I: 45
K_D: 51.6
