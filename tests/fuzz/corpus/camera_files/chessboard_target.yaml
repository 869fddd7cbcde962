# The ACFR capture's board (ACFR-RPG/camera_2d_lidar_calibration, examples/chessboard.pdf):
# 12 x 9 squares, so 11 x 8 inner corners, as OpenCV finds them in all five images.
# The square: 20.0 mm on the PDF printed at 100 % (its squares are 56.76 pt), but the
# capture says 19 mm, a 95 % print, and the data agree: the laser points fit the board
# planes to 2.5 mm rms with 19 mm squares and to 8.2 mm with 20 mm
# (results/real/acfr_2d_lidar_camera/square_size.csv, scripts/acfr).
format: lkcalib-target/1
kind: chessboard
rows: 8
cols: 11
square: 0.019
description: ACFR camera_2d_lidar_calibration example board, 11 x 8 inner corners
