# Gains that fbverify certifies for the rover on the smaller passive domain of
# model-small-passive.yaml (|pitch|, |roll| <= 0.1 rad, |z| <= 5 cm). They are the original
# authors' own 1.2 kg-payload tuning (commented in authors_ros1_joints.yaml: p 85, i 25, d 16).
# The paper's gains on this domain (gains-paper-small-passive.yaml) sit within 2% of the (46)
# threshold and were inconclusive at 30 s per constant. On the full +-0.5 rad domain the paper's
# gains (gains-paper.yaml) certify, after a longer search of k_g (README.md).
model: model-small-passive.yaml
alpha: 0.5
K_P: 85
K_I: 25
K_D: 16
