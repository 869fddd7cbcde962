#!/usr/bin/python3
"""The layering of lkcalib, checked on the sources: every #include of a project header
must point to the same stage or to one the stage may use (src/CMakeLists.txt links the
same DAG), and the folder-level include graph of src/, sim/ and emulators/ must have no cycle.

Usage: check_layers.py SOURCE_DIR        Prints 'N passed, N failed'; exits 1 on a failure.
"""
import os
import re
import sys

# Stage -> the stages it may include (and links). Keep in step with src/CMakeLists.txt.
ALLOWED = {
    "common": set(),
    "geometry": {"common"},
    "correspondences": {"common", "geometry"},
    "sensor": {"common"},
    "io": {"common", "geometry", "correspondences", "sensor"},
    "calib": {"common", "geometry", "correspondences"},
    "eval": {"common", "geometry", "correspondences", "calib"},
    "extraction": {"common", "geometry", "correspondences", "sensor"},
    "capture": {"common", "geometry", "correspondences", "sensor", "io"},
    "import": {"common", "geometry", "correspondences", "sensor", "io"},
    "fusion": {"common", "geometry", "sensor"},
    "vision": {"common", "geometry", "correspondences", "sensor", "io"},
    "synthetic": {"common", "geometry", "correspondences", "sensor"},
    "sim": {"common", "geometry", "correspondences", "sensor", "io", "synthetic", "vision"},
    "emulators": {"common", "geometry", "correspondences", "sensor", "io"},
    "pipeline": {"common", "geometry", "correspondences", "sensor", "io", "calib", "eval",
                 "extraction", "fusion", "capture", "vision"},
    "experiment": {"common", "geometry", "correspondences", "sensor", "io", "calib", "eval",
                   "extraction", "sim", "synthetic", "fusion", "pipeline", "vision"},
    "cli": {"common", "geometry", "correspondences", "sensor", "io", "calib", "eval",
            "extraction", "experiment", "sim", "synthetic", "capture", "import", "fusion",
            "pipeline", "vision"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def stage_of_file(relative):
    parts = relative.split("/")
    if parts[0] == "src" and len(parts) > 3 and parts[1] == "lkcalib":
        return parts[2]
    if parts[0] in ("sim", "emulators"):
        return parts[0]
    return None


def stage_of_include(path):
    parts = path.split("/")
    if parts[0] == "lkcalib" and len(parts) > 2:
        return parts[1]
    if parts[0] in ("sim", "emulators"):
        return parts[0]
    return None


def main(source_dir):
    passed = failed = 0
    edges = {}
    for top in ("src", "sim", "emulators"):
        for root, _, files in os.walk(os.path.join(source_dir, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cc", ".h.in")):
                    continue
                path = os.path.join(root, name)
                relative = os.path.relpath(path, source_dir)
                stage = stage_of_file(relative)
                if stage is None:
                    continue
                if stage not in ALLOWED:
                    print(f"FAIL {relative}: folder '{stage}' is not a known stage")
                    failed += 1
                    continue
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        match = INCLUDE.match(line)
                        if not match:
                            continue
                        target = stage_of_include(match.group(1))
                        if target is None or target == stage:
                            continue
                        edges.setdefault(stage, set()).add(target)
                        if target in ALLOWED[stage]:
                            passed += 1
                        else:
                            failed += 1
                            print(f"FAIL {relative}:{number}: stage '{stage}' includes "
                                  f"'{match.group(1)}' of stage '{target}', which it may not use")
    # No cycle in the folder graph (depth-first search with colours).
    colour = {}

    def visit(node, trail):
        nonlocal failed
        colour[node] = "grey"
        for nxt in sorted(edges.get(node, ())):
            if colour.get(nxt) == "grey":
                failed += 1
                print("FAIL include cycle: " + " -> ".join(trail + [node, nxt]))
            elif nxt not in colour:
                visit(nxt, trail + [node])
        colour[node] = "black"

    for node in sorted(edges):
        if node not in colour:
            visit(node, [])
    passed += 1 if failed == 0 else 0
    print(f"{passed} passed, {failed} failed")
    return 1 if failed or not passed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
