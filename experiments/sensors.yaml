# The sensor report: every sensor model of the simulator against the measurement that
# anchors it (docs/sensors.md), on scenes made for it. `scripts/reproduce` runs
#   lkcalib experiment experiments/sensors.yaml --out results/sensors
# and tests/experiments fails when a checked property leaves its tolerance.
format: lkcalib-sensors/1
simulate: sim/paper_rig.yaml   # the sensor models under test: the paper rig's
seed: 1
models:                        # Kinect noise models, each as an overlay on the rig
  - name: kinect               # the default, anchored
    checked: true
  - name: kinect_simkinect     # simkinect's values, for comparison (about 2.8 x)
    overlay: sim/overlays/simkinect.yaml
    checked: false
depth:
  # A wall facing the camera exactly (0 deg) and as faced by hand (2 deg), and planes turned
  # about the vertical, inside the default mode's 0.8-4 m; the central (2 w + 1)^2 pixels.
  distances: [0.85, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 3.9]
  incidences_deg: [0, 2, 30, 45]   # 0: reported only (one disparity: the phase error)
  window_px: 60
captures:
  # The paper's captures pose by pose: 1.4826 MAD of the depth error on the target.
  configs: [sim/paper_chessboard.yaml, sim/paper_modified.yaml]
  erosion_px: 4
laser:
  ranges: [0.3, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0]   # white wall, normal incidence
  scans: 200
  crenel_ranges: [1.0, 2.0, 3.0]
  crenel_incidences_deg: [0, 10, 20, 30, 40, 45]
  crenel_anchor: {range: 2.0, incidence_deg: 30, amplitude: 0.0576}  # the paper's Figure 4
  dropout_range: 2.0
  dropout_incidences_deg: [0, 5, 10, 15, 20, 25, 28, 30, 32, 35, 40, 45, 50, 55, 60]
  dropout_onset_fraction: 0.05  # "drop out" = 5 % of the segment's returns lost
  dropout_anchor_deg: 30        # the paper: from about 30 deg
  # The random error of a real URG-04LX (hokuyo_node, 2010): CCNYRoboticsLab/scan_tools'
  # laser_scan_matcher/demo/demo.bag as laser_scan_matcher_demo.bag, its static start
  # measured by `lkcalib laser-noise` (scripts/reproduce; results/sensors/urg04lx_noise/).
  sigma_anchor:
    file: ../results/sensors/urg04lx_noise/ranges.csv
    from: 0.5
    to: 3.0
    source: "real Hokuyo URG-04LX: laser_scan_matcher_demo.bag (CCNYRoboticsLab/scan_tools laser_scan_matcher/demo/demo.bag, 2010), static start, lkcalib laser-noise (results/sensors/urg04lx_noise/ranges.csv)"
tolerances:                     # |model / anchor - 1| allowed, by property
  depth_sigma: 0.20             # the issue's +-20 % from 1 to 4 m, to 45 deg
  depth_sigma_capture: 0.20     # and at every pose of both captures
  laser_range_sigma: 0.25       # against the real URG-04LX's (issue 23: +-25 % at 0.5-3 m)
  crenel_amplitude: 0.20
  dropout_onset_deg: 0.20       # +-6 deg around "about 30 deg"
