# A fusion scenario (the paper's Figure 8): the calibration rig in front of a table and a
# chair, the target set aside. The laser sees only their legs; the Kinect sees the top.
# Same sensors as experiments/sim/paper_chessboard.yaml (see its sources).
format: lkcalib-sim/1
description: table and chair in front of the robot, for fusion
seed: 8
poses: 1
rig:
  depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0.0, 0.10, 0.0]}
  laser_height: 0.45
target:
  pattern: chessboard
sampler:
  min_distance: 3.0     # the target stays out of the way, at the back
  max_distance: 3.5
  max_yaw_deg: 0
  max_pitch_deg: 0
scene:
  furniture:
    - {kind: table, x: 1.6, y: 0.1, yaw_deg: 10, width: 1.2, depth: 0.8, height: 0.75}
    - {kind: chair, x: 1.5, y: -0.9, yaw_deg: -20}
