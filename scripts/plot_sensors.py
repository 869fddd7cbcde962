#!/usr/bin/python3
"""Figures of results/sensors/ from the curves `lkcalib experiment experiments/sensors.yaml`
wrote there:

depth_sigma.png  depth sigma against distance, every scene and model, with Khoshelham &
                 Oude Elberink's and Nguyen et al.'s measured curves
laser_sigma.png  laser random error against range, with the datasheet's half bound
crenels.png      crenel amplitude against incidence per range, with the paper's 5.76 cm
dropouts.png     share of the returns lost along the chessboard segment against incidence

Usage: /usr/bin/python3 scripts/plot_sensors.py results/sensors
Needs Debian's python3-matplotlib and python3-numpy (installed by scripts/setup).
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

METADATA = {"Software": None, "Creation Time": None}  # no version or date: stable bytes


def rows(folder, name):
    with open(os.path.join(folder, name)) as f:
        return list(csv.DictReader(f))


def finish(fig, ax, folder, name, xlabel, ylabel, title, legend_size=8, ncol=1):
    """Labels, title, grid and legend of a one-axes figure, then save it."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=legend_size, ncol=ncol)
    save(fig, folder, name)


def save(fig, folder, name):
    fig.tight_layout()
    fig.savefig(os.path.join(folder, name), dpi=90, metadata=METADATA)
    plt.close(fig)


def depth_figure(folder):
    series = defaultdict(list)
    for row in rows(folder, "depth_sigma.csv"):
        series[(row["model"], row["scene"])].append((float(row["z_m"]), float(row["sigma_m"])))
    fig, ax = plt.subplots(figsize=(8, 5))
    z = np.linspace(0.8, 4.0, 100)
    ax.plot(z, 1000 * 1.425e-3 * z**2, "k-", lw=2, label="Khoshelham & Oude Elberink 2012")
    ax.plot(z, 1000 * (0.0012 + 0.0019 * (z - 0.4) ** 2), "k--", lw=1.5,
            label="Nguyen, Izadi & Lovell 2012 (10-60 deg)")
    markers = {"wall": "s", "plane": "^", "paper_chessboard": "o", "paper_modified": "D"}
    for (model, scene), points in sorted(series.items()):
        points.sort()
        kind = scene.split(" ")[0]
        colour = "tab:red" if "simkinect" in model else "tab:blue"
        ax.plot([p[0] for p in points], [1000 * p[1] for p in points], markers.get(kind, "x"),
                color=colour, ms=4, alpha=0.7, linestyle="none",
                label=f"{model}: {scene}")
    finish(fig, ax, folder, "depth_sigma.png", "depth z (m)", "random error sigma_z (mm)",
           "Simulated Kinect depth noise about a plane, against measured Kinects",
           legend_size=6, ncol=2)


def laser_figure(folder):
    data = rows(folder, "laser_sigma.csv")
    r = [float(d["range_m"]) for d in data]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(r, [1000 * float(d["sigma_m"]) for d in data], "o-", label="simulated URG-04LX")
    ax.plot(r, [1000 * float(d["datasheet_half_bound_m"]) for d in data], "k--",
            label="datasheet accuracy / 2 (uncertain)")
    finish(fig, ax, folder, "laser_sigma.png", "range (m)", "sigma (mm)",
           "Laser random error, white wall, normal incidence")


def crenel_figure(folder):
    series = defaultdict(list)
    for d in rows(folder, "crenels.csv"):
        series[float(d["range_m"])].append((float(d["incidence_deg"]), float(d["amplitude_m"])))
    fig, ax = plt.subplots(figsize=(6, 4))
    for rng, points in sorted(series.items()):
        points.sort()
        ax.plot([p[0] for p in points], [100 * p[1] for p in points], "o-", label=f"{rng:.1f} m")
    ax.plot([30], [5.76], "k*", ms=14, label="the paper's Figure 4 (2 m, 30 deg assumed)")
    finish(fig, ax, folder, "crenels.png", "incidence (deg)",
           "crenel amplitude, black - white (cm)",
           "Chessboard crenels of the laser")


def dropout_figure(folder):
    data = rows(folder, "dropouts.csv")
    angle = [float(d["incidence_deg"]) for d in data]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(angle, [100 * float(d["segment_loss_rate"]) for d in data], "o-", label="segment")
    ax.plot(angle, [100 * float(d["dark_loss_rate"]) for d in data], "s--", label="dark squares")
    ax.axvline(30, color="k", lw=1, label="the paper: from about 30 deg")
    finish(fig, ax, folder, "dropouts.png", "incidence (deg)", "returns lost (%)",
           "Laser dropouts on the chessboard at 2 m")


def main(folder):
    depth_figure(folder)
    laser_figure(folder)
    crenel_figure(folder)
    dropout_figure(folder)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
