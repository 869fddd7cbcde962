# Fusion scenario "wall" (the paper's Figure 7): a wall-like panel both sensors see, so
# the fused scan is the laser's own. Same rig and sensors as the calibration captures
# (../sim/paper_rig.yaml); the target stands out of the way at the back.
format: lkcalib-sim/1
base: ../sim/paper_rig.yaml
description: fusion scenario, a 1 m wide, 1.2 m high panel at an angle
seed: 7
poses: 3
write_raw_disparity: false
sampler:
  min_distance: 3.2
  max_distance: 3.5
  max_yaw_deg: 0
  max_pitch_deg: 0
scene:
  robot_height: 1.0
  furniture:
    - {kind: wall, x: 1.6, y: 0.1, yaw_deg: 25, width: 1.0, depth: 0.05, height: 1.2}
