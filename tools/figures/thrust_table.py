#!/usr/bin/python3
"""thrust_table: net thrust of the controller's drive gait in the simplified snakeboard model, against the rotor and
pad amplitudes, the gait frequency and the speed.

    /usr/bin/python3 tools/figures/thrust_table.py --sim build/tools/snakeboard_sim/snakeboard_sim
                     [--rolling-resistance 0.005] [--rolling-damping 0.0019]

The gait is the controller's (controller/src/ride_planner.cc): rotor psi = a_r sin(w t), front pad 2 a_p sin(w t),
back pad still (forward thrust); the backward gait is its mirror image. Each entry starts the model at speed v
along the board and integrates two gait periods; the thrust is the mean acceleration along the board's heading,
m/s^2. The model's parameters are the fit of tools/identify to the velocity scenario (docs/tools.md):
m 6 kg, l 0.112 m, J 0.008, Jr 0.0726, Jw 0.00128 kg m^2. The first column is the gait's thrust on a lossless board
(it does not depend on the speed); the others are the net acceleration with the wheels' losses, by default those
tools/identify --coast finds on the simulated board (Crr 0.005, rolling damping 0.0019 1/s; docs/snakeboard.md).
"""

import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

FIT = ["--m", "6", "--l", "0.112", "--J", "0.008", "--Jr", "0.0726", "--Jw", "0.00128"]


def thrust(sim, a_r, a_p, w, v, backward=False, losses=()):
    period = 2 * math.pi / w
    pads = f"{2 * a_p},0" if backward else f"0,{2 * a_p}"
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "run.csv")
        subprocess.run([sim, "--input", "shape", "--a", f"{a_r},{pads}", "--w", f"{w},{w},{w}", "--phase", "0,0,0",
                        "--duration", f"{2 * period}", "--dt", "0.0005", "--output-period", "0.001",
                        "--initial", f"0,0,0,{v},0,0", "--csv", path] + FIT + list(losses), check=True,
                       capture_output=True)
        rows = list(csv.DictReader(open(path)))
    def along(row):
        th = float(row["theta"])
        return float(row["xd"]) * math.cos(th) + float(row["yd"]) * math.sin(th)
    return (along(rows[-1]) - along(rows[0])) / (float(rows[-1]["t"]) - float(rows[0]["t"]))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sim", required=True)
    p.add_argument("--rolling-resistance", type=float, default=0.005, help="Crr of the lossy columns")
    p.add_argument("--rolling-damping", type=float, default=0.0019, help="1/s, of the lossy columns")
    args = p.parse_args()
    losses = ["--rolling-resistance", str(args.rolling_resistance), "--rolling-damping", str(args.rolling_damping)]
    speeds = [0.0, 0.5, 1.0]
    print("| a_r (rad) | a_p (rad) | w (rad/s) | lossless | " + " | ".join(f"v = {v} m/s" for v in speeds) + " |")
    print("|---|---|---|---|" + "---|" * len(speeds))
    for a_r, a_p in [(0.06, 0.06), (0.12, 0.06), (0.12, 0.12), (0.2, 0.12)]:
        for w in [6.0, 8.0, 10.0]:
            cells = [f"{thrust(args.sim, a_r, a_p, w, 0.5):+.4f}"]
            cells += [f"{thrust(args.sim, a_r, a_p, w, v, losses=losses):+.4f}" for v in speeds]
            print(f"| {a_r} | {a_p} | {w} | " + " | ".join(cells) + " |")
    print()
    print("Backward gait (back pad in phase with the rotor), a_r = a_p = 0.12, w = 6, with the losses: " +
          ", ".join(f"v = {v}: {thrust(args.sim, 0.12, 0.12, 6.0, v, backward=True, losses=losses):+.4f}"
                    for v in (0.0, -0.5, -1.0)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
