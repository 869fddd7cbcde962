# How this folder was made; the only file that changes from run to run.
command: lkcalib experiment experiments/fusion_real_unit.yaml --out results/fusion_real_unit
lkcalib: lkcalib 0.1.0 (git 9b5c6db4170fd62ff7ea0faedfc38ebcf1cb6e02)
libraries: Ceres 2.1.0, Eigen 3.4.0, PCL 1.13.0, libpng 1.6.39, Boost 1.74.0, Embree 3.13.5
config:
  format: lkcalib-fusion/1
  calibration:
    simulate: sim/paper_modified.yaml
    overlay: &1 {depth_camera: {unit_fx: 590, unit_fy: 590, unit_disparity_offset_px: 0.25}}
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
    - {name: wall, simulate: fusion/wall.yaml, overlay: *1}
    - {name: table, simulate: fusion/table.yaml, overlay: *1}
    - {name: chair, simulate: fusion/chair.yaml, overlay: *1}
resolved_sim_configs:
  calibration:
    format: lkcalib-sim/1
    seed: 2015
    threads: 2
    poses: 16
    write_raw_disparity: true
    roi_growth: 0.25
    write_roi: true
    rig:
      depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0, 0.10000000000000001, 0]}
      laser_height: 0.45000000000000001
    depth_camera:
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
      unit_fx: 590
      unit_fy: 590
      unit_disparity_offset_px: 0.25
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
    target:
      pattern: modified
      width: 0.80000000000000004
      height: 0.80000000000000004
      square: 0.088999999999999996
      band_centre: 0.40000000000000002
      band_height: 0.16
      marker_size: 0.088999999999999996
      charuco_marker: 0
      dictionary: DICT_4X4_50
      tag_spacing: 0.29999999999999999
      albedo_black: 0.050000000000000003
      albedo_white: 0.90000000000000002
    sampler:
      min_distance: 1.2
      max_distance: 3
      max_azimuth_deg: 15
      max_yaw_deg: 35
      max_pitch_deg: 25
      max_height_jitter: 0.029999999999999999
      max_attempts: 100000
    scene:
      floor: true
      floor_albedo: 0.29999999999999999
      back_wall_distance: 4.5
      side_wall_distance: 2.5
      wall_albedo: 0.59999999999999998
    color_camera:
      render: false
      width: 640
      height: 480
      fx: 522
      fy: 524.5
      cx: 321.30000000000001
      cy: 242.09999999999999
      distortion:
        - 0.16
        - -0.31
        - 0.001
        - -0.0015
        - 0
      samples: 2
      ambient: 0.34999999999999998
      blur_sigma_px: 0.5
      noise_sigma: 2
      exposure: 255
      camera_from_depth: {R: [0.99996192306417131, 0, 0.0087265354983739347, 0, 1, 0, -0.0087265354983739347, 0, 0.99996192306417131], t: [0.025000000000000001, 0, 0]}
  scenarios:
    wall:
      format: lkcalib-sim/1
      seed: 7
      threads: 2
      poses: 3
      write_raw_disparity: false
      roi_growth: 0.25
      write_roi: true
      rig:
        depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0, 0.10000000000000001, 0]}
        laser_height: 0.45000000000000001
      depth_camera:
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
        unit_fx: 590
        unit_fy: 590
        unit_disparity_offset_px: 0.25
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
      target:
        pattern: chessboard
        width: 0.80000000000000004
        height: 0.80000000000000004
        square: 0.088999999999999996
        band_centre: 0.40000000000000002
        band_height: 0.16
        marker_size: 0.088999999999999996
        charuco_marker: 0
        dictionary: DICT_4X4_50
        tag_spacing: 0.29999999999999999
        albedo_black: 0.050000000000000003
        albedo_white: 0.90000000000000002
      sampler:
        min_distance: 3.2000000000000002
        max_distance: 3.5
        max_azimuth_deg: 15
        max_yaw_deg: 0
        max_pitch_deg: 0
        max_height_jitter: 0.029999999999999999
        max_attempts: 100000
      scene:
        furniture:
          - kind: wall
            x: 1.6000000000000001
            y: 0.10000000000000001
            yaw_deg: 25
            width: 1
            depth: 0.050000000000000003
            height: 1.2
            leg: 0.050000000000000003
            elevation: 0
            albedo: 0.40000000000000002
        floor: true
        floor_albedo: 0.29999999999999999
        back_wall_distance: 4.5
        side_wall_distance: 2.5
        wall_albedo: 0.59999999999999998
        robot_height: 1
      color_camera:
        render: false
        width: 640
        height: 480
        fx: 522
        fy: 524.5
        cx: 321.30000000000001
        cy: 242.09999999999999
        distortion:
          - 0.16
          - -0.31
          - 0.001
          - -0.0015
          - 0
        samples: 2
        ambient: 0.34999999999999998
        blur_sigma_px: 0.5
        noise_sigma: 2
        exposure: 255
        camera_from_depth: {R: [0.99996192306417131, 0, 0.0087265354983739347, 0, 1, 0, -0.0087265354983739347, 0, 0.99996192306417131], t: [0.025000000000000001, 0, 0]}
    table:
      format: lkcalib-sim/1
      seed: 8
      threads: 2
      poses: 3
      write_raw_disparity: false
      roi_growth: 0.25
      write_roi: true
      rig:
        depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0, 0.10000000000000001, 0]}
        laser_height: 0.45000000000000001
      depth_camera:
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
        unit_fx: 590
        unit_fy: 590
        unit_disparity_offset_px: 0.25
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
      target:
        pattern: chessboard
        width: 0.80000000000000004
        height: 0.80000000000000004
        square: 0.088999999999999996
        band_centre: 0.40000000000000002
        band_height: 0.16
        marker_size: 0.088999999999999996
        charuco_marker: 0
        dictionary: DICT_4X4_50
        tag_spacing: 0.29999999999999999
        albedo_black: 0.050000000000000003
        albedo_white: 0.90000000000000002
      sampler:
        min_distance: 3.2000000000000002
        max_distance: 3.5
        max_azimuth_deg: 15
        max_yaw_deg: 0
        max_pitch_deg: 0
        max_height_jitter: 0.029999999999999999
        max_attempts: 100000
      scene:
        furniture:
          - kind: table
            x: 1.8
            y: 0
            yaw_deg: 10
            width: 1.2
            depth: 0.80000000000000004
            height: 0.75
            leg: 0.050000000000000003
            elevation: 0
            albedo: 0.40000000000000002
        floor: true
        floor_albedo: 0.29999999999999999
        back_wall_distance: 4.5
        side_wall_distance: 2.5
        wall_albedo: 0.59999999999999998
        robot_height: 1
      color_camera:
        render: false
        width: 640
        height: 480
        fx: 522
        fy: 524.5
        cx: 321.30000000000001
        cy: 242.09999999999999
        distortion:
          - 0.16
          - -0.31
          - 0.001
          - -0.0015
          - 0
        samples: 2
        ambient: 0.34999999999999998
        blur_sigma_px: 0.5
        noise_sigma: 2
        exposure: 255
        camera_from_depth: {R: [0.99996192306417131, 0, 0.0087265354983739347, 0, 1, 0, -0.0087265354983739347, 0, 0.99996192306417131], t: [0.025000000000000001, 0, 0]}
    chair:
      format: lkcalib-sim/1
      seed: 9
      threads: 2
      poses: 3
      write_raw_disparity: false
      roi_growth: 0.25
      write_roi: true
      rig:
        depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0, 0.10000000000000001, 0]}
        laser_height: 0.45000000000000001
      depth_camera:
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
        unit_fx: 590
        unit_fy: 590
        unit_disparity_offset_px: 0.25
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
      target:
        pattern: chessboard
        width: 0.80000000000000004
        height: 0.80000000000000004
        square: 0.088999999999999996
        band_centre: 0.40000000000000002
        band_height: 0.16
        marker_size: 0.088999999999999996
        charuco_marker: 0
        dictionary: DICT_4X4_50
        tag_spacing: 0.29999999999999999
        albedo_black: 0.050000000000000003
        albedo_white: 0.90000000000000002
      sampler:
        min_distance: 3.2000000000000002
        max_distance: 3.5
        max_azimuth_deg: 15
        max_yaw_deg: 0
        max_pitch_deg: 0
        max_height_jitter: 0.029999999999999999
        max_attempts: 100000
      scene:
        furniture:
          - kind: chair
            x: 1.5
            y: -0.14999999999999999
            yaw_deg: -20
            width: 0.45000000000000001
            depth: 0.45000000000000001
            height: 0.40000000000000002
            leg: 0.029999999999999999
            elevation: 0
            albedo: 0.40000000000000002
        floor: true
        floor_albedo: 0.29999999999999999
        back_wall_distance: 4.5
        side_wall_distance: 2.5
        wall_albedo: 0.59999999999999998
        robot_height: 1
      color_camera:
        render: false
        width: 640
        height: 480
        fx: 522
        fy: 524.5
        cx: 321.30000000000001
        cy: 242.09999999999999
        distortion:
          - 0.16
          - -0.31
          - 0.001
          - -0.0015
          - 0
        samples: 2
        ambient: 0.34999999999999998
        blur_sigma_px: 0.5
        noise_sigma: 2
        exposure: 255
        camera_from_depth: {R: [0.99996192306417131, 0, 0.0087265354983739347, 0, 1, 0, -0.0087265354983739347, 0, 0.99996192306417131], t: [0.025000000000000001, 0, 0]}
