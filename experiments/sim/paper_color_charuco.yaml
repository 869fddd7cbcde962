# The paper's rig with the colour camera its modified target was designed for (Devaux et
# al. 2014, Sec. 2.2: the chessboard and markers "so that a conventional camera can be
# calibrated too"): a Kinect-v1-like RGB camera 2.5 cm beside the depth camera, seeing a
# ChArUco board of the paper's size (7 x 7 squares of 11 cm, 8 cm markers: 2.3 px a
# marker bit at 3 m; 36 inner corners, where 6 x 6 squares of 12.5 cm gave 25 and planes
# too unsure for the extrinsic's 0.5 deg on one camera of three) at the paper's 16 poses. The colour
# camera is paper_rig.yaml's, rendered here.
format: lkcalib-sim/1
base: paper_rig.yaml
description: paper rig with a colour camera, ChArUco target (7 x 7 squares of 11 cm), 16 poses
seed: 2016
target:
  pattern: charuco
  square: 0.11
  charuco_marker: 0.08
  dictionary: DICT_4X4_50
color_camera:
  render: true          # the rig's colour camera (paper_rig.yaml)
