# Fusion scenario "chair": a chair whose seat (40 cm) is below the laser (45 cm): the
# laser sees the legs and the backrest behind the seat, the Kinect the seat's front edge.
# Same rig and sensors as the calibration captures (../sim/paper_rig.yaml); the target
# stands out of the way at the back.
format: lkcalib-sim/1
base: ../sim/paper_rig.yaml
description: fusion scenario, a chair with a 40 cm seat, backrest away from the robot
seed: 9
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
    - {kind: chair, x: 1.5, y: -0.15, yaw_deg: -20, height: 0.40}
