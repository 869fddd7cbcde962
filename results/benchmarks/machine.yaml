# The machine and revision of the runs in this folder (scripts/bench).
date: 2026-12-17T13:29:27Z
revision: 4bb91c4
cpu: "Intel(R) Xeon(R) Processor"
cores: 2
