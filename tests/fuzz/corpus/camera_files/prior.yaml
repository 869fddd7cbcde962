# What a user of the ACFR rig would know without the data: both sensors mounted level
# (a spirit level: 0.5 deg in roll and pitch) and facing the same way (laser x forward =
# camera z, laser y left = camera -x, laser z up = camera -y); the lidar's height against
# the camera is not documented, so the prior says only "within 10 cm". The horizontal
# offsets and the yaw are left free (1 m, 90 deg): the data determine them. These are
# assumptions, not measurements of that rig: results/real/acfr_2d_lidar_camera/README.md
# shows what a looser prior (2 deg) changes.
format: lkcalib-prior/1
parent_frame: camera
child_frame: laser
R: [0, -1, 0, 0, 0, -1, 1, 0, 0]
t: [0.0, 0.0, 0.0]
sigma_t_m: [1.0, 0.10, 1.0]
sigma_rot_deg: [0.5, 90.0, 0.5]
source: "nominal mounting (level, facing forward); height not documented"
