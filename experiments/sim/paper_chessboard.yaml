# The paper's chessboard capture (Devaux et al. 2014, Section 3.1): 16 poses of an
# 80 x 80 cm board with 89 mm squares. Everything but the pattern is the paper's rig
# (paper_rig.yaml, with its sources).
format: lkcalib-sim/1
base: paper_rig.yaml
description: paper chessboard target, 16 poses
seed: 2014
target:
  pattern: chessboard
