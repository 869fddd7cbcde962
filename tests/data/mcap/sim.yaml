# The simulated capture the MCAP fixtures were written from (make_mcap_fixtures.mjs); the
# importer's test simulates it again (the simulator is deterministic) and compares.
format: lkcalib-sim/1
base: ../../../experiments/sim/paper_modified.yaml
poses: 5
