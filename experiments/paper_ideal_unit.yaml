# experiments/paper.yaml with a Kinect that matches its nominal calibration exactly (no
# overlay): what the method errors are when only noise, quantisation and crenels remain.
# `scripts/reproduce` runs it into results/paper_ideal_unit/.
format: lkcalib-experiment/1
targets:
  - name: chessboard
    simulate: sim/paper_chessboard.yaml
  - name: modified
    simulate: sim/paper_modified.yaml
methods: all
extraction:
  plane_threshold: 0.02
  ransac_iterations: 1000
  laser_line_threshold: 0.07
  project_onto_line: true
leave_one_pose_out: true
table3: [chessboard, modified]
figure_pose: 3
reference: paper/reference.yaml   # the paper's Table 1, set beside ours in the README
