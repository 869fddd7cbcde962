# The machine and revision of the runs in this folder (scripts/bench).
date: 2026-12-17T19:55:15Z
revision: 8f07030
cpu: "Intel(R) Xeon(R) Processor"
cores: 2
