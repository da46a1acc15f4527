#!/usr/bin/env python3
"""Figures of the simplified snakeboard from snakeboard_sim CSV output.

Regenerate the paper's Fig. 4 (drive, parking, rotate gaits from rest) and Fig. 7 (drive gait uphill and downhill):
    /usr/bin/python3 tools/figures/make_snakeboard_figures.py --sim build/tools/snakeboard_sim/snakeboard_sim --out figures/
Plot one run (used by `snakeboard_sim --plot`):
    /usr/bin/python3 tools/figures/make_snakeboard_figures.py --plot-csv run.csv --png run.png [--l 0.2]
"""

import argparse
import csv
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DRIVE_CYCLES_S = 6 * 2 * math.pi     # six cycles of the 1 rad/s drive gait
PARKING_CYCLES_S = 4 * 2 * math.pi   # four common periods of the 3:2 parking gait
ROTATE_CYCLES_S = 3 * 2 * math.pi    # three common periods of the 2:1 rotate gait
INCLINE_RAD = 0.002                  # Fig. 7 slope; +x of the world is uphill for a positive incline
INCLINE_GAIT = ["--gait", "drive_literature", "--w", "4,4,4"]  # w = 4: enough thrust to beat the wheels' losses
INCLINE_DURATION_S = 30.0
# The wheels' losses of the lossy runs: what tools/identify --coast finds on the simulated board (docs/snakeboard.md).
LOSSES = ["--rolling-resistance", "0.005", "--rolling-damping", "0.0019"]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no data rows")
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def draw_boards(ax, run, half_length, count=12):
    """Board axis from back to front axle, and both axles as short ticks, at `count` evenly spaced samples."""
    n = len(run["t"])
    for i in sorted({round(k * (n - 1) / max(count - 1, 1)) for k in range(count)}):
        x, y, th = run["x"][i], run["y"][i], run["theta"][i]
        c, s = math.cos(th), math.sin(th)
        bx, by, fx, fy = x - half_length * c, y - half_length * s, x + half_length * c, y + half_length * s
        ax.plot([bx, fx], [by, fy], color="tab:gray", lw=2, solid_capstyle="round")
        ax.plot(fx, fy, "o", color="tab:red", ms=3)  # front pad
        for (px, py), phi in (((bx, by), run["phi_b"][i]), ((fx, fy), run["phi_f"][i])):
            ax_n = (-math.sin(th + phi), math.cos(th + phi))  # axle direction: normal to the rolling direction
            w = 0.35 * half_length
            ax.plot([px - w * ax_n[0], px + w * ax_n[0]], [py - w * ax_n[1], py + w * ax_n[1]], color="k", lw=1)


def plot_path(ax, run, half_length, title):
    ax.plot(run["x"], run["y"], color="tab:blue", lw=1.2, label="board centre")
    draw_boards(ax, run, half_length)
    ax.set_title(title)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)


def plot_single(csv_path, png_path, half_length):
    run = read_csv(csv_path)
    fig, ax = plt.subplots(figsize=(6, 5))
    plot_path(ax, run, half_length, os.path.basename(csv_path))
    fig.tight_layout()
    fig.savefig(png_path, dpi=120)


def run_sim(sim, csv_path, args):
    cmd = [sim, *args, "--csv", csv_path]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed: {result.stderr.strip()}")
    print(f"{os.path.basename(csv_path)}: {result.stdout.strip()}")
    return read_csv(csv_path)


def make_fig4(sim, out, half_length):
    gaits = [("drive", DRIVE_CYCLES_S, "(a) drive"), ("parking", PARKING_CYCLES_S, "(b) parking"),
             ("rotate", ROTATE_CYCLES_S, "(c) rotate")]
    fig, axes = plt.subplots(1, 3, figsize=(15, 5))
    for ax, (gait, duration, title) in zip(axes, gaits):
        run = run_sim(sim, os.path.join(out, f"fig4_{gait}.csv"),
                      ["--gait", gait, "--duration", f"{duration:.6f}", "--output-period", "0.02"])
        plot_path(ax, run, half_length, f"{title} gait, from rest, {duration:.1f} s")
    fig.suptitle("Simplified snakeboard: centre path for the Table II gaits (shape inputs)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_gaits.png"), dpi=120)


def make_fig7(sim, out, half_length):
    fig, axes = plt.subplots(2, 2, figsize=(12, 8))
    for col, (incline, title) in enumerate(((INCLINE_RAD, "(a) uphill"), (-INCLINE_RAD, "(b) downhill"))):
        common = ["--incline", f"{incline}", "--duration", f"{INCLINE_DURATION_S}", "--output-period", "0.02"]
        name = "up" if incline > 0 else "down"
        runs = {
            "drive gait, Crr 0.005": run_sim(sim, os.path.join(out, f"fig7_{name}.csv"), INCLINE_GAIT + common + LOSSES),
            "drive gait, lossless": run_sim(sim, os.path.join(out, f"fig7_{name}_lossless.csv"), INCLINE_GAIT + common),
            "no gait, Crr 0.005": run_sim(sim, os.path.join(out, f"fig7_{name}_passive.csv"),
                                          ["--gait", "drive", "--a", "0,0,0"] + common + LOSSES),
            "no gait, lossless": run_sim(sim, os.path.join(out, f"fig7_{name}_passive_lossless.csv"),
                                         ["--gait", "drive", "--a", "0,0,0"] + common),
        }
        # The ground tilts about y by the incline: +x climbs when it is positive and descends when it is negative.
        slope_of_x = "uphill" if incline > 0 else "downhill"
        plot_path(axes[0][col], runs["drive gait, Crr 0.005"], half_length,
                  f"{title}: incline {incline:+.3f} rad, +x {slope_of_x}, Crr 0.005")
        ax = axes[1][col]
        for (label, run), style in zip(runs.items(), ("-", ":", "--", "-.")):
            ax.plot(run["t"], run["x"], style, label=label)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"x [m] (+x {slope_of_x})")
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.suptitle("Simplified snakeboard on an incline (eq. 26), drive gait a = (0.7, -0.3, 0.3), w = 4 rad/s, "
                 "with and without the wheels' losses")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7_incline.png"), dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sim", help="path of the snakeboard_sim executable")
    parser.add_argument("--out", help="output directory for the figures and their CSVs")
    parser.add_argument("--plot-csv", help="plot one snakeboard_sim CSV instead")
    parser.add_argument("--png", help="PNG path for --plot-csv")
    parser.add_argument("--l", type=float, default=0.2, help="centre-to-axle distance for drawing the board [m]")
    args = parser.parse_args()
    if args.plot_csv:
        if not args.png:
            parser.error("--plot-csv needs --png")
        plot_single(args.plot_csv, args.png, args.l)
        return 0
    if not args.sim or not args.out:
        parser.error("give --sim and --out (or --plot-csv and --png)")
    os.makedirs(args.out, exist_ok=True)
    make_fig4(args.sim, args.out, args.l)
    make_fig7(args.sim, args.out, args.l)
    print(f"wrote {os.path.join(args.out, 'fig4_gaits.png')} and {os.path.join(args.out, 'fig7_incline.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
