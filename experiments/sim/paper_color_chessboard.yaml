# The paper's rig with the colour camera its modified target was designed for (Devaux et
# al. 2014, Sec. 2.2: the chessboard and markers "so that a conventional camera can be
# calibrated too"): a Kinect-v1-like RGB camera 2.5 cm beside the depth camera, seeing the
# paper's 80 x 80 cm chessboard (7 x 7 inner corners) at the paper's 16 poses. The colour
# camera's block is here, not in paper_rig.yaml, so that the paper's depth captures keep
# their run time and bytes; any config can add one the same way.
format: lkcalib-sim/1
base: paper_rig.yaml
description: paper rig with a colour camera, chessboard target, 16 poses
seed: 2015
target:
  pattern: chessboard
color_camera:
  width: 640
  height: 480
  fx: 522.0             # a Kinect v1 RGB camera at 640 x 480 is near 525 px (uncertain)
  fy: 524.5
  cx: 321.3
  cy: 242.1
  distortion: [0.16, -0.31, 0.001, -0.0015, 0.0]   # plumb_bob, a mild lens (uncertain)
  # p_camera = R p_depth + t: the RGB camera 2.5 cm to the depth camera's left as it looks
  # (Kinect v1, uncertain), turned 0.5 deg.
  camera_from_depth: {R: [0.99996192306417131, 0, 0.0087265354983739347, 0, 1, 0, -0.0087265354983739347, 0, 0.99996192306417131], t: [0.025, 0.0, 0.0]}
  samples: 2
  blur_sigma_px: 0.5
  noise_sigma: 2.0
