# The URG-04LX's random error as the datasheet's accuracy read as a 2-sigma bound (+-10 mm
# to 1 m, +-1 % of range beyond): the laser model before it was measured on a real
# recording (experiments/sim/paper_rig.yaml, results/sensors/urg04lx_noise/). An accuracy
# bound also holds the bias, so it overstates the random error 2-5 times at 0.5-3 m.
laser:
  noise_sigma_near: 0.005
  noise_near_limit: 1.0
  noise_fraction_far: 0.005
  noise_sigma_max: 0.0
