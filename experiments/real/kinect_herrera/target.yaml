# The board of the Kinect calibration toolbox's sample data (Herrera, Kannala & Heikkilä;
# ../shared/data/real/kinect_herrera/README.md): a checkerboard of 8 x 6 inner corners and
# 40 mm squares glued on a larger grey plane held on a tripod.
format: lkcalib-target/1
kind: chessboard
rows: 6
cols: 8
square: 0.040
description: Kinect calibration toolbox sample board, 8 x 6 inner corners, 40 mm
