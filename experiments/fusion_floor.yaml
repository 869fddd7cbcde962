# experiments/fusion.yaml with the floor dropped by its own plane: PCL's RANSAC finds it in
# every frame among the depth points below the scan plane, with each calibration
# (extraction/floor_plane.h), and the height band starts below the floor. The height band
# of fusion.yaml assumes the laser parallel to the floor: a laser pitched 1 deg puts the
# floor into the band from about 3 m on. `scripts/reproduce` runs it into
# results/fusion_floor/.
format: lkcalib-fusion/1
calibration:
  simulate: sim/paper_modified.yaml
methods: all
extraction:
  plane_threshold: 0.02
  ransac_iterations: 1000
  laser_line_threshold: 0.07
  project_onto_line: true
fusion:
  floor: ransac
  floor_clearance: 0.05     # m above the fitted floor: what fusion.yaml's band keeps
  min_height: -1.0          # below the floor (45 cm down): the floor plane does the work
  max_height: 0.55          # the robot's height, 1 m
  range_min: 0.2
  range_max: 5.6
detection_tolerance: 0.10
perturbations:              # as fusion.yaml
  - {name: pitch_1deg, rotation_deg: [0, 1, 0]}
  - {name: pitch_3deg, rotation_deg: [0, 3, 0]}
  - {name: yaw_3deg, rotation_deg: [0, 0, 3]}
  - {name: x_5cm, translation_m: [0.05, 0, 0]}
  - {name: z_-5cm, translation_m: [0, 0, -0.05]}
maps: [rt, truth+pitch_3deg]
figure_pose: 0
scenarios:
  - {name: wall, simulate: fusion/wall.yaml}
  - {name: table, simulate: fusion/table.yaml}
  - {name: chair, simulate: fusion/chair.yaml}
