# The paper's Section 4 on simulated scenes with ground truth (issue 13): what fusing the
# Kinect into the laser scan gains on a wall, a table and a chair, with the true extrinsic
# and with each method's estimate from a calibration capture of the same rig, so that the
# cost of calibration error shows. `scripts/reproduce` runs it into results/fusion/.
format: lkcalib-fusion/1
calibration:
  simulate: sim/paper_modified.yaml   # 16 poses of the modified target, the paper rig
methods: all
extraction:                 # as experiments/paper.yaml
  plane_threshold: 0.02
  ransac_iterations: 1000
  laser_line_threshold: 0.07
  project_onto_line: true
fusion:
  # Laser frame, z up; the laser is 45 cm above the floor (sim/paper_rig.yaml):
  min_height: -0.40         # 5 cm above the floor: the floor is dropped, low obstacles kept
  max_height: 0.55          # the robot's height, 1 m (scene.robot_height of the scenarios)
  range_min: 0.2
  range_max: 5.6            # the laser's own maximum
detection_tolerance: 0.10   # m: a beam is detected when its range is within 10 cm of the truth
# The truth moved by one known error (laser frame: x forward, y left, z up; a rotation
# vector in degrees): what calibration error costs, beyond the methods' small errors here.
perturbations:
  - {name: pitch_1deg, rotation_deg: [0, 1, 0]}
  - {name: pitch_3deg, rotation_deg: [0, 3, 0]}
  - {name: yaw_3deg, rotation_deg: [0, 0, 3]}
  - {name: x_5cm, translation_m: [0.05, 0, 0]}
  - {name: z_-5cm, translation_m: [0, 0, -0.05]}
maps: [truth, rt, truth+pitch_3deg]   # calibrations whose pictures are drawn
figure_pose: 0
scenarios:
  - {name: wall, simulate: fusion/wall.yaml}     # the paper's Figure 7
  - {name: table, simulate: fusion/table.yaml}   # the paper's Figure 8
  - {name: chair, simulate: fusion/chair.yaml}
