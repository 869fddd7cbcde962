# The paper's modified-target capture (Devaux et al. 2014, Figure 3 right, Section 3.1):
# 16 poses of an 80 x 80 cm board, white band across the scan line, markers above, 89 mm
# chessboard below. Everything but the target is the paper's rig (paper_rig.yaml, with
# its sources).
format: lkcalib-sim/1
base: paper_rig.yaml
description: paper modified target (white band where the laser crosses), 16 poses
seed: 2015
target:
  pattern: modified
  band_centre: 0.40     # P, Fig. 3 right: white band where the scan plane crosses (uncertain size)
  band_height: 0.16
  marker_size: 0.089    # P: visual markers above the band
