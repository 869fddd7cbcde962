# How this folder was made; the only file that changes from run to run.
command: lkcalib experiment experiments/sensors.yaml --out results/sensors
lkcalib: lkcalib 0.1.0 (git 9b5c6db4170fd62ff7ea0faedfc38ebcf1cb6e02)
libraries: Ceres 2.1.0, Eigen 3.4.0, PCL 1.13.0, libpng 1.6.39, Boost 1.74.0, Embree 3.13.5
config:
  format: lkcalib-sensors/1
  simulate: sim/paper_rig.yaml
  seed: 1
  models:
    - name: kinect
      checked: true
    - name: kinect_simkinect
      overlay: sim/overlays/simkinect.yaml
      checked: false
  depth:
    distances: [0.85, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 3.9]
    incidences_deg: [0, 2, 30, 45]
    window_px: 60
  captures:
    configs: [sim/paper_chessboard.yaml, sim/paper_modified.yaml]
    erosion_px: 4
  laser:
    ranges: [0.3, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0]
    scans: 200
    crenel_ranges: [1.0, 2.0, 3.0]
    crenel_incidences_deg: [0, 10, 20, 30, 40, 45]
    crenel_anchor: {range: 2.0, incidence_deg: 30, amplitude: 0.0576}
    dropout_range: 2.0
    dropout_incidences_deg: [0, 5, 10, 15, 20, 25, 28, 30, 32, 35, 40, 45, 50, 55, 60]
    dropout_onset_fraction: 0.05
    dropout_anchor_deg: 30
    sigma_anchor:
      file: ../results/sensors/urg04lx_noise/ranges.csv
      from: 0.5
      to: 3.0
      source: "real Hokuyo URG-04LX: laser_scan_matcher_demo.bag (CCNYRoboticsLab/scan_tools laser_scan_matcher/demo/demo.bag, 2010), static start, lkcalib laser-noise (results/sensors/urg04lx_noise/ranges.csv)"
  tolerances:
    depth_sigma: 0.20
    depth_sigma_capture: 0.20
    laser_range_sigma: 0.25
    crenel_amplitude: 0.20
    dropout_onset_deg: 0.20
resolved_sensors:
  kinect:
    width: 640
    height: 480
    fx: 575.81569999999999
    fy: 575.81569999999999
    cx: 314.5
    cy: 235.5
    baseline: 0.074999999999999997
    subpixel_steps: 8
    disparity_noise_px: 0.050000000000000003
    lateral_jitter_px: 0.80000000000000004
    lateral_jitter_mode: edge
    nguyen_axial_noise: false
    min_range: 0.80000000000000004
    max_range: 4
    raw_offset: 1090
    unit_fx: 0
    unit_fy: 0
    unit_disparity_offset_px: 0
    disparity_distortion: ""
  kinect_simkinect:
    width: 640
    height: 480
    fx: 575.81569999999999
    fy: 575.81569999999999
    cx: 314.5
    cy: 235.5
    baseline: 0.074999999999999997
    subpixel_steps: 8
    disparity_noise_px: 0.16669999999999999
    lateral_jitter_px: 0.5
    lateral_jitter_mode: ray
    nguyen_axial_noise: false
    min_range: 0.80000000000000004
    max_range: 4
    raw_offset: 1090
    unit_fx: 0
    unit_fy: 0
    unit_disparity_offset_px: 0
    disparity_distortion: ""
  laser:
    angle_min: -2.0861999999999998
    angle_increment: 0.0061358999999999997
    beams: 682
    range_min: 0.02
    range_max: 5.5999999999999996
    noise_sigma_near: 0.0030000000000000001
    noise_near_limit: 1
    noise_fraction_far: 0.0033
    noise_sigma_max: 0.0045999999999999999
    bias_black: 0.032500000000000001
    bias_incidence_gain: 5
    bias_reference_range: 2
    bias_range_exponent: 1
    dropout_max: 0.80000000000000004
    dropout_onset_deg: 30
    dropout_width_deg: 4
    min_return_cosine: 0.02
    mixed_pixels: true
    beam_divergence: 0.01
    mixed_pixel_jump: 0.10000000000000001
