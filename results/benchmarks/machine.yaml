# The machine and revision of the runs in this folder (scripts/bench).
date: 2026-12-17T20:49:24Z
revision: f81ed5f
cpu: "Intel(R) Xeon(R) Processor"
cores: 2
