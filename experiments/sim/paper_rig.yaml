# The paper's rig and capture (Devaux et al. 2014, Section 3.1), the base every
# calibration scene starts from: 16 poses of an 80 x 80 cm board, low-cost 2-D laser
# below a Kinect on a robot. A target config names this file as its `base` and sets the
# pattern, the seed and its description (paper_chessboard.yaml, paper_modified.yaml).
# Sources: docs/sensors.md (A), the paper (P). Values marked uncertain are ours.
format: lkcalib-sim/1
threads: 2              # output is identical on any thread count
poses: 16               # P: 16 poses per target
write_raw_disparity: true
roi_growth: 0.25        # the user's rough box: target box grown 25 % each side (uncertain)
rig:
  # p_depth = R p_laser + t. Laser x forward, y left, z up; depth x right, y down, z
  # forward; laser 10 cm below the Kinect (P, Figure 5; the 10 cm is uncertain).
  depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0.0, 0.10, 0.0]}
  laser_height: 0.45    # m above the floor (uncertain)
depth_camera:
  width: 640            # A: Kinect v1 depth at 640 x 480
  height: 480
  fx: 575.8157          # A: ROS/OpenNI default intrinsics
  fy: 575.8157
  cx: 314.5
  cy: 235.5
  baseline: 0.075       # A: b ~ 7.5 cm (wiki.ros.org kinect_calibration/technical)
  subpixel_steps: 8     # A: disparity in 1/8 px steps
  # Random error anchored to measured Kinects (A; checked by results/sensors/):
  # Khoshelham & Oude Elberink 2012 sigma_z = 1.425e-3 z^2 is a disparity sigma of
  # 1.425e-3 b f = 0.0615 px, of which the 1/8 px rounding gives (1/8)/sqrt(12) = 0.036 px:
  disparity_noise_px: 0.05     # the Gaussian rest, sqrt(0.0615^2 - 0.036^2)
  lateral_jitter_px: 0.8       # A: Nguyen et al. 2012 lateral noise sigma_L ~ 0.8 px ...
  lateral_jitter_mode: edge    # ... moving edges only: their axial noise is flat to 60 deg
  nguyen_axial_noise: false    # A: Nguyen et al. 2012 axial model, off (disparity noise covers it)
  # simkinect's values (1/6 px, 0.5 px shifting the ray) are overlays/simkinect.yaml.
  min_range: 0.8        # A: default mode 0.8-4.0 m
  max_range: 4.0
  raw_offset: 1090      # raw = 1090 - 8 d (doff, ROS kinect_calibration; uncertain)
laser:
  angle_min: -2.0862    # A: SCIP 2.0, steps 44..725 of 1024, front step 384
  angle_increment: 0.0061359   # A: 2 pi / 1024
  beams: 682
  range_min: 0.02       # A: 20-5600 mm
  range_max: 5.6
  # Random error (checked by results/sensors/, laser_range_sigma): measured on a real
  # URG-04LX recording, CCNYRoboticsLab/scan_tools' laser_scan_matcher/demo/demo.bag (2010,
  # hokuyo_node; its first 3 s before the robot drives off), with `lkcalib laser-noise`:
  # results/sensors/urg04lx_noise/ranges.csv, 3.0 mm at 0.5-1 m, 4.2 at 1-1.5, 4.5 at 1.5-2,
  # 4.7 at 2-3 m. Fitted: 3 mm to 1 m, 0.33 % of range beyond, at most 4.6 mm (beyond 3 m
  # not measured: held). The datasheet's accuracy read as 2 sigma (+-10 mm to 1 m, +-1 %
  # beyond; 2-5 times larger) is experiments/sim/overlays/urg04lx_datasheet.yaml.
  noise_sigma_near: 0.003
  noise_near_limit: 1.0
  noise_fraction_far: 0.0033
  noise_sigma_max: 0.0046
  # Colour bias (crenels, checked against P Figure 4's 5.76 cm): black reads 3.25 cm long
  # at 2 m and 0 deg, x (1 + 5 (1/cos - 1)), x range / 2 m: 5.76 cm at 2 m and 30 deg for
  # a single beam; measured along a board (median black - white, incidences spread by the
  # beam angles and dark returns thinned by dropouts) it is 5.25 cm. The paper does not give
  # that pose's distance and incidence, nor the growth laws (uncertain).
  bias_black: 0.0325
  bias_incidence_gain: 5.0
  bias_reference_range: 2.0
  bias_range_exponent: 1.0     # crenels grow with distance (P); linear is uncertain
  # Dropouts on dark squares start at the onset (a tenth of dropout_max there): P sees
  # returns drop out "from about 30 deg"; 5 % of a segment's returns are lost at 30.6 deg
  # (results/sensors/, dropout_onset_deg). The maximum and width are uncertain.
  dropout_max: 0.8
  dropout_onset_deg: 30.0
  dropout_width_deg: 4.0
  min_return_cosine: 0.02
  mixed_pixels: true           # A: footprint < 20 mm at 2 m
  beam_divergence: 0.01
  mixed_pixel_jump: 0.10
# The colour camera beside the Kinect (the paper's Sec. 2.2: the target keeps a chessboard
# and markers "so that a conventional camera can be calibrated too"). Not rendered here, so
# that the paper's depth captures keep their run time and bytes: a capture that wants its
# images says `color_camera: {render: true}` (paper_color_chessboard.yaml, ...).
color_camera:
  render: false
  width: 640
  height: 480
  fx: 522.0             # a Kinect v1 RGB camera at 640 x 480 is near 525 px (uncertain)
  fy: 524.5
  cx: 321.3
  cy: 242.1
  distortion: [0.16, -0.31, 0.001, -0.0015, 0.0]   # plumb_bob, a mild lens (uncertain)
  # p_camera = R p_depth + t: the RGB camera 2.5 cm to the depth camera's left as it looks
  # (Kinect v1, uncertain), turned 0.5 deg.
  camera_from_depth: {R: [0.99996192306417131, 0, 0.0087265354983739347, 0, 1, 0, -0.0087265354983739347, 0, 0.99996192306417131], t: [0.025, 0.0, 0.0]}
  samples: 2
  blur_sigma_px: 0.5
  noise_sigma: 2.0
target:
  pattern: chessboard
  width: 0.80           # P: 80 x 80 cm
  height: 0.80
  square: 0.089         # P: 89 x 89 mm
  albedo_black: 0.05    # near-infrared albedo of print and paper (uncertain)
  albedo_white: 0.90
sampler:
  min_distance: 1.2     # m; P: "different distances"; full board in view from ~1.2 m
  max_distance: 3.0
  max_azimuth_deg: 15
  max_yaw_deg: 35       # P: "different orientations"; losses from 30 deg are in the data
  max_pitch_deg: 25
  max_height_jitter: 0.03
scene:
  floor: true
  floor_albedo: 0.3
  back_wall_distance: 4.5
  side_wall_distance: 2.5
  wall_albedo: 0.6
