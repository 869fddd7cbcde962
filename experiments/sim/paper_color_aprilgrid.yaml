# The paper's rig with its colour camera (paper_color_chessboard.yaml) seeing an aprilgrid
# of the paper's size instead: Kalibr's layout, 6 x 6 tag36h11 tags of 10 cm, 3 cm apart
# (Kalibr's tagSpacing 0.3), 1.25 cm a tag bit (3.3 px at 2 m). The tags only, without
# Kalibr's small squares between them (vision/aprilgrid_detection.h).
format: lkcalib-sim/1
base: paper_color_chessboard.yaml
description: paper rig with a colour camera, aprilgrid target (6 x 6 tags of 10 cm), 16 poses
seed: 2017
target:
  pattern: aprilgrid
  square: 0.10          # the tag's black square
  tag_spacing: 0.3
  dictionary: tag36h11
