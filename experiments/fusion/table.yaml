# Fusion scenario "table" (the paper's Figure 8): a table in front of the robot whose top
# the 2-D laser passes under; it sees the four legs, the Kinect sees the top. Same rig
# and sensors as the calibration captures (../sim/paper_rig.yaml, with its sources); the
# target stands out of the way at the back. The table is inside the Kinect's 57 deg
# field of view (its corners within +-24 deg), so every beam on it can be filled.
format: lkcalib-sim/1
base: ../sim/paper_rig.yaml
description: fusion scenario, a 1.2 x 0.8 m table 75 cm high
seed: 8
poses: 3                # three frames of the same scene (independent noise)
write_raw_disparity: false
sampler:
  min_distance: 3.2     # the target at the back, facing the robot
  max_distance: 3.5
  max_yaw_deg: 0
  max_pitch_deg: 0
scene:
  robot_height: 1.0     # m above the floor: obstacles up to here stop the robot (uncertain)
  furniture:
    - {kind: table, x: 1.8, y: 0.0, yaw_deg: 10, width: 1.2, depth: 0.8, height: 0.75}
