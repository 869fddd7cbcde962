# The paper's Section 3: both targets captured with the same rig, every method, Tables 1-3
# and Figure 6. `scripts/reproduce` runs it into results/paper/.
format: lkcalib-experiment/1
targets:
  - name: chessboard
    simulate: sim/paper_chessboard.yaml   # relative to this file
  - name: modified
    simulate: sim/paper_modified.yaml
methods: all
extraction:
  plane_threshold: 0.02       # m, RANSAC plane inliers (Kinect steps are 3-25 mm at 1-3 m)
  ransac_iterations: 1000
  laser_line_threshold: 0.07  # m, keeps crenels of the paper's 5.76 cm on the target line
  project_onto_line: true     # the paper corrects the laser points onto their fitted line
leave_one_pose_out: true
table3: [chessboard, modified]  # Table 3 compares these two
figure_pose: 3                  # the pose shown in Figures 1, 2 and 4
