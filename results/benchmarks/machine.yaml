# The machine and revision of the runs in this folder (scripts/bench).
date: 2026-12-17T13:04:25Z
revision: c5d9f58+changes
cpu: "Intel(R) Xeon(R) Processor"
cores: 2
