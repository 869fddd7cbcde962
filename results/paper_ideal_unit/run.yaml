command: "lkcalib experiment experiments/paper_ideal_unit.yaml --out results/paper_ideal_unit"
date: 2026-12-13T13:52:40Z
git_revision: 7af9cc067397a579171ba48e6a7f9e11e96848eb
methods: [linear, t, rt, rt-ipopt, beam]
extraction: {plane_threshold: 0.02, ransac_iterations: 1000, laser_line_threshold: 0.07, project_onto_line: true}
leave_one_pose_out: true
targets:
  - name: chessboard
    simulate: experiments/sim/paper_chessboard.yaml
    resolved_config: |
      format: lkcalib-sim/1
      description: paper chessboard target, 16 poses
      seed: 2014
      threads: 2
      poses: 16
      write_raw_disparity: true
      roi_growth: 0.25
      rig:
        depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0.0, 0.10, 0.0]}
        laser_height: 0.45
      depth_camera:
        width: 640
        height: 480
        fx: 575.8157
        fy: 575.8157
        cx: 314.5
        cy: 235.5
        baseline: 0.075
        subpixel_steps: 8
        disparity_noise_px: 0.1667
        lateral_jitter_px: 0.5
        nguyen_axial_noise: false
        min_range: 0.8
        max_range: 4.0
        raw_offset: 1090
      laser:
        angle_min: -2.0862
        angle_increment: 0.0061359
        beams: 682
        range_min: 0.02
        range_max: 5.6
        noise_sigma_near: 0.005
        noise_near_limit: 1.0
        noise_fraction_far: 0.005
        bias_black: 0.0325
        bias_incidence_gain: 5.0
        bias_reference_range: 2.0
        bias_range_exponent: 1.0
        dropout_max: 0.8
        dropout_onset_deg: 30.0
        dropout_width_deg: 4.0
        min_return_cosine: 0.02
        mixed_pixels: true
        beam_divergence: 0.01
        mixed_pixel_jump: 0.10
      target:
        pattern: chessboard
        width: 0.80
        height: 0.80
        square: 0.089
        albedo_black: 0.05
        albedo_white: 0.90
      sampler:
        min_distance: 1.2
        max_distance: 3.0
        max_azimuth_deg: 15
        max_yaw_deg: 35
        max_pitch_deg: 25
        max_height_jitter: 0.03
      scene:
        floor: true
        floor_albedo: 0.3
        back_wall_distance: 4.5
        side_wall_distance: 2.5
        wall_albedo: 0.6
  - name: modified
    simulate: experiments/sim/paper_modified.yaml
    resolved_config: |
      format: lkcalib-sim/1
      description: paper modified target (white band where the laser crosses), 16 poses
      seed: 2015
      threads: 2
      poses: 16
      write_raw_disparity: true
      roi_growth: 0.25
      rig:
        depth_from_laser: {R: [0, -1, 0, 0, 0, -1, 1, 0, 0], t: [0.0, 0.10, 0.0]}
        laser_height: 0.45
      depth_camera:
        width: 640
        height: 480
        fx: 575.8157
        fy: 575.8157
        cx: 314.5
        cy: 235.5
        baseline: 0.075
        subpixel_steps: 8
        disparity_noise_px: 0.1667
        lateral_jitter_px: 0.5
        nguyen_axial_noise: false
        min_range: 0.8
        max_range: 4.0
        raw_offset: 1090
      laser:
        angle_min: -2.0862
        angle_increment: 0.0061359
        beams: 682
        range_min: 0.02
        range_max: 5.6
        noise_sigma_near: 0.005
        noise_near_limit: 1.0
        noise_fraction_far: 0.005
        bias_black: 0.0325
        bias_incidence_gain: 5.0
        bias_reference_range: 2.0
        bias_range_exponent: 1.0
        dropout_max: 0.8
        dropout_onset_deg: 30.0
        dropout_width_deg: 4.0
        min_return_cosine: 0.02
        mixed_pixels: true
        beam_divergence: 0.01
        mixed_pixel_jump: 0.10
      target:
        pattern: modified
        width: 0.80
        height: 0.80
        square: 0.089
        band_centre: 0.40
        band_height: 0.16
        marker_size: 0.089
        albedo_black: 0.05
        albedo_white: 0.90
      sampler:
        min_distance: 1.2
        max_distance: 3.0
        max_azimuth_deg: 15
        max_yaw_deg: 35
        max_pitch_deg: 25
        max_height_jitter: 0.03
      scene:
        floor: true
        floor_albedo: 0.3
        back_wall_distance: 4.5
        side_wall_distance: 2.5
        wall_albedo: 0.6
