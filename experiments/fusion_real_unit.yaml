# experiments/fusion.yaml with the Kinect of experiments/paper.yaml: a unit with its own
# calibration error (unit_fx/unit_fy 590 px against the nominal 575.8, a 0.25 px disparity
# offset; one plausible unit, uncertain, see paper.yaml). The same unit takes the
# calibration capture and the scenarios. On it `rt` is 7 deg / 173 mm from the truth
# (results/paper/), `rt-depth` finds the unit; this shows what that costs and gains when
# fusing. `scripts/reproduce` runs it into results/fusion_real_unit/.
format: lkcalib-fusion/1
calibration:
  simulate: sim/paper_modified.yaml
  overlay: &real_unit {depth_camera: {unit_fx: 590, unit_fy: 590, unit_disparity_offset_px: 0.25}}
methods: all
extraction:
  plane_threshold: 0.02
  ransac_iterations: 1000
  laser_line_threshold: 0.07
  project_onto_line: true
fusion: {min_height: -0.40, max_height: 0.55, range_min: 0.2, range_max: 5.6}
detection_tolerance: 0.10
maps: [truth, rt, rt-depth]
figure_pose: 0
scenarios:
  - {name: wall, simulate: fusion/wall.yaml, overlay: *real_unit}
  - {name: table, simulate: fusion/table.yaml, overlay: *real_unit}
  - {name: chair, simulate: fusion/chair.yaml, overlay: *real_unit}
