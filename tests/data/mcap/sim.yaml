# The simulated capture the MCAP fixtures were written from (make_mcap_fixtures.mjs); the
# importer's test simulates it again (the simulator is deterministic) and compares.
format: lkcalib-sim/1
base: ../../../experiments/sim/paper_modified.yaml
poses: 5
# The laser noise the fixtures were written with (the datasheet's reading, the model before
# it was measured on a real URG-04LX: experiments/sim/overlays/urg04lx_datasheet.yaml).
laser: {noise_sigma_near: 0.005, noise_near_limit: 1.0, noise_fraction_far: 0.005,
        noise_sigma_max: 0.0}
