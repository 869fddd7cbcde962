# The paper's rig with the colour camera its modified target was designed for (Devaux et
# al. 2014, Sec. 2.2: the chessboard and markers "so that a conventional camera can be
# calibrated too"): a Kinect-v1-like RGB camera 2.5 cm beside the depth camera, seeing the
# paper's 80 x 80 cm chessboard (7 x 7 inner corners) at the paper's 16 poses. The colour
# camera is paper_rig.yaml's, rendered here.
format: lkcalib-sim/1
base: paper_rig.yaml
description: paper rig with a colour camera, chessboard target, 16 poses
seed: 2015
target:
  pattern: chessboard
color_camera:
  render: true          # the rig's colour camera (paper_rig.yaml)
