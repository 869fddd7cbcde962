# The simkinect (Handa et al., ICL-NUIM) Kinect noise, the simulator's default before it was
# anchored to measured Kinects: a Gaussian pixel shift of the whole ray (sigma 0.5 px) and
# Gaussian disparity noise of 1/6 px before the 1/8 px rounding (docs/sensors.md). Its random
# error about a plane is about 2.8 times Khoshelham & Oude Elberink's measured
# 1.425e-3 z^2 (results/sensors/sensor_fidelity.csv, model "simkinect").
# Use it as an experiment target's `overlay: sim/overlays/simkinect.yaml`.
depth_camera:
  disparity_noise_px: 0.1667
  lateral_jitter_px: 0.5
  lateral_jitter_mode: ray
