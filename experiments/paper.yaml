# The paper's Section 3: both targets captured with the same rig, every method, Tables 1-3
# and Figure 6. `scripts/reproduce` runs it into results/paper/.
#
# The sim configs model a Kinect that matches its nominal calibration exactly. The
# paper's was a real unit, converted by a driver with the nominal constants, so the
# overlay below gives this unit its own (Basalt-style overlay, same for both targets):
#   unit_fx/unit_fy 590 px   real units have 571-594 px against the nominal 575.8 (anchors.md)
#   unit_disparity_offset_px 0.25  puts 4 m off by ~9 cm, the size of the error of the
#                            common raw-to-metres fit (anchors.md, "off by ~10 cm at 4 m")
# Both values are one plausible unit, not measured ones (uncertain). Without them
# (experiments/paper_ideal_unit.yaml) every error is about 4 times smaller than the paper's.
format: lkcalib-experiment/1
targets:
  - name: chessboard
    simulate: sim/paper_chessboard.yaml   # relative to this file
    overlay: &real_unit {depth_camera: {unit_fx: 590, unit_fy: 590, unit_disparity_offset_px: 0.25}}
  - name: modified
    simulate: sim/paper_modified.yaml
    overlay: *real_unit
methods: all
extraction:
  plane_threshold: 0.02       # m, RANSAC plane inliers (Kinect steps are 3-25 mm at 1-3 m)
  ransac_iterations: 1000
  laser_line_threshold: 0.07  # m, keeps crenels of the paper's 5.76 cm on the target line
  project_onto_line: true     # the paper corrects the laser points onto their fitted line
leave_one_pose_out: true
table3: [chessboard, modified]  # Table 3 compares these two
figure_pose: 3                  # the pose shown in Figures 1, 2 and 4
reference: paper/reference.yaml   # the paper's Table 1, set beside ours in the README
