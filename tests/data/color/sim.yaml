# A small colour capture for the importer's tests: the paper's rig with its colour camera
# (experiments/sim/paper_color_chessboard.yaml), 3 poses; tests/import/write_ros1_bag.py
# writes it as a bag with its colour topic and CameraInfo.
format: lkcalib-sim/1
base: ../../../experiments/sim/paper_color_chessboard.yaml
poses: 3
