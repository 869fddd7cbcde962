#!/usr/bin/python3
"""The README's speed tables, written from the Google Benchmark JSON files in
results/benchmarks/ (scripts/bench), with ratios beside the absolute times.

Usage: bench_tables.py --write README.md   rewrite the block between the markers
       bench_tables.py --check README.md   exit 1 naming the first line that differs
The block starts at BEGIN and ends at END below; everything else in the file is left alone.
"""
import json
import os
import sys

BEGIN = "<!-- speed tables: written by scripts/bench from results/benchmarks/; do not edit -->"
END = "<!-- end of the speed tables -->"
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
FOLDER = os.path.join(ROOT, "results", "benchmarks")
BINARIES = ["calib_benchmark", "sim_benchmark", "trial_benchmark", "fusion_benchmark"]
TO_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def fail(message):
    print("bench_tables.py: " + message, file=sys.stderr)
    sys.exit(2)


def load():
    """{run_name: entry} of the medians (or the single runs) of every binary."""
    runs = {}
    for binary in BINARIES:
        path = os.path.join(FOLDER, binary + ".json")
        try:
            with open(path) as f:
                data = json.load(f)
        except (OSError, ValueError) as e:
            fail("%s: cannot read the benchmark run (%s); run scripts/bench" % (path, e))
        for entry in data.get("benchmarks", []):
            if entry.get("run_type") == "aggregate" and entry.get("aggregate_name") != "median":
                continue
            name = entry.get("run_name", entry.get("name"))
            entry["ms"] = entry["real_time"] * TO_MS[entry.get("time_unit", "ns")]
            # The yardstick runs in two binaries: each binary's own is kept apart.
            if name == "BM_EmbreeBareIntersect16" and binary != "sim_benchmark":
                name = binary + ":" + name
            runs[name] = entry
    return runs


def machine():
    path = os.path.join(FOLDER, "machine.yaml")
    fields = {}
    try:
        with open(path) as f:
            for line in f:
                if line.startswith("#") or ":" not in line:
                    continue
                key, value = line.split(":", 1)
                fields[key.strip()] = value.strip().strip('"')
    except OSError as e:
        fail("%s: cannot read (%s); run scripts/bench" % (path, e))
    for key in ("date", "revision", "cpu", "cores"):
        if key not in fields:
            fail("%s: no %s" % (path, key))
    return fields


def ms(value):
    """Three significant digits, in ms."""
    if value >= 100:
        return "%.0f ms" % value
    if value >= 10:
        return "%.1f ms" % value
    if value >= 1:
        return "%.2f ms" % value
    return "%.3f ms" % value


def get(runs, name):
    if name not in runs:
        fail("results/benchmarks/: no run of %s; run scripts/bench" % name)
    return runs[name]


def tables(runs, m):
    out = []
    out.append(BEGIN)
    out.append("From `scripts/bench` on %s, revision %s, %s, %s cores: medians of 5 "
               "repetitions interleaved at random, one core each (`results/benchmarks/`)." %
               (m["date"], m["revision"], m["cpu"], m["cores"]))
    out.append("")
    out.append("Calibration (`calib_benchmark`; noisy scene, linear start):")
    out.append("")
    out.append("| benchmark | 16 poses × 80 points | 1 000 poses × 700 points |")
    out.append("|---|---|---|")
    methods = ["Linear", "TranslationOnly", "RotationTranslation", "RotationTranslationIpopt",
               "Beam", "RotationTranslationDepth"]
    for method in methods:
        small = get(runs, "BM_%s/16/80" % method)["ms"]
        large = get(runs, "BM_%s/1000/700" % method)["ms"]
        note = ""
        if method == "RotationTranslationDepth":
            rt = get(runs, "BM_RotationTranslation/16/80")["ms"]
            note = " (%.1f × `rt`)" % (small / rt)
        out.append("| `BM_%s` | %s%s | %s |" % (method, ms(small), note, ms(large)))
    total = sum(get(runs, "BM_%s/16/80" % method)["ms"] for method in methods)
    every = get(runs, "BM_CalibrateAllMethods/16/80")["ms"]
    out.append("| `BM_CalibrateAllMethods` (all six, covariance) | %s (%.2f × the sum of the "
               "six above, %s) | |" % (ms(every), every / total, ms(total)))
    out.append("")
    bare = get(runs, "BM_EmbreeBareIntersect16")["ms"]
    out.append("Simulator (`sim_benchmark`; the paper's chessboard scene, 640 × 480):")
    out.append("")
    out.append("| benchmark | time | / bare Embree |")
    out.append("|---|---|---|")
    out.append("| `BM_EmbreeBareIntersect16` (the frame's rays, bare `rtcIntersect16`) | %s | 1 |"
               % ms(bare))
    labels = {0: "through the Kinect model: edge jitter, noise, 1/8 px, depth PNG values",
              1: "without lateral jitter",
              2: "plus raw disparity and target mask, as `simulate` writes",
              3: "the jitter in `ray` mode: jittered rays, no edge test"}
    for k in range(4):
        t = get(runs, "BM_RenderDepthFrame/%d" % k)["ms"]
        out.append("| `BM_RenderDepthFrame/%d` (%s) | %s | %.2f |" % (k, labels[k], ms(t), t / bare))
    out.append("| `BM_LaserScan` (682 beams, bias, noise, dropouts, mixed pixels) | %s | |"
               % ms(get(runs, "BM_LaserScan")["ms"]))
    out.append("")
    trial = get(runs, "BM_SimulatedTrial16Poses")
    out.append("A sweep's trial (`trial_benchmark`):")
    out.append("")
    out.append("| benchmark | time | ratio |")
    out.append("|---|---|---|")
    parts = ", ".join("%s %s" % (key[:-2], ms(1e3 * trial[key]))
                      for key in ("render_s", "extract_s", "bound_s", "solve_s") if key in trial)
    trial_bare = get(runs, "trial_benchmark:BM_EmbreeBareIntersect16")["ms"]
    out.append("| `BM_SimulatedTrial16Poses` (render, extract, bound, every method; %s) | %s | "
               "%.2f × 16 bare frames |" % (parts, ms(trial["ms"]), trial["ms"] / (16 * trial_bare)))
    out.append("| `BM_EmbreeBareIntersect16` in this binary (the yardstick of the ratio above, "
               "run interleaved with the trial) | %s | |" % ms(trial_bare))
    out.append("| `BM_AnalyticTrial16Poses` (analytic correspondences, the paper's methods) | "
               "%s | |" % ms(get(runs, "BM_AnalyticTrial16Poses")["ms"]))
    if "BM_SmokeSweep" in runs:
        sweep = runs["BM_SmokeSweep"]
        per_trial = sweep["ms"] / sweep.get("trials", 12)
        out.append("| `BM_SmokeSweep` (`experiments/sweeps/smoke.yaml`, one thread, SQLite and "
                   "files), a trial | %s | %.2f × the in-process trial |" %
                   (ms(per_trial), per_trial / trial["ms"]))
    out.append("")
    fuse = get(runs, "BM_FuseFrame")["ms"]
    out.append("Fusion (`fusion_benchmark`): `BM_FuseFrame`, one 640 × 480 depth frame (every "
               "pixel valid) into a 682-beam scan, **%s**, %.2f × a bare Embree frame." %
               (ms(fuse), fuse / bare))
    out.append(END)
    return out


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("--write", "--check"):
        fail("usage: bench_tables.py --write|--check README.md")
    path = sys.argv[2]
    with open(path) as f:
        text = f.read().split("\n")
    if BEGIN not in text or END not in text:
        fail("%s: no speed-table block (the lines %r ... %r)" % (path, BEGIN, END))
    first, last = text.index(BEGIN), text.index(END)
    wanted = tables(load(), machine())
    if sys.argv[1] == "--write":
        with open(path + ".tmp", "w") as f:
            f.write("\n".join(text[:first] + wanted + text[last + 1:]))
        os.replace(path + ".tmp", path)
        return
    have = text[first:last + 1]
    for k, (a, b) in enumerate(zip(have, wanted)):
        if a != b:
            print("%s:%d: the speed table says\n  %s\nbut results/benchmarks/ gives\n  %s\n"
                  "(run scripts/bench, or scripts/bench_tables.py --write README.md)" %
                  (path, first + k + 1, a, b), file=sys.stderr)
            sys.exit(1)
    if len(have) != len(wanted):
        print("%s: the speed tables have %d lines, results/benchmarks/ gives %d" %
              (path, len(have), len(wanted)), file=sys.stderr)
        sys.exit(1)
    print("the README's speed tables are results/benchmarks/'s")


if __name__ == "__main__":
    main()
