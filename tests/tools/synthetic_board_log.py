"""A log of the board's motion made from the simplified snakeboard model itself (snakeboard_sim), written as
SIM_GROUND_TRUTH messages with Gaussian noise on every logged coordinate and rate: a log whose true model
parameters are known, for tools/identify."""

import csv
import os
import subprocess

import numpy as np

import tool_paths
from csb_tools import lcm_log
from csb.ground_truth_t import ground_truth_t

COORDS = ["x", "y", "theta", "psi", "phi_b", "phi_f"]
RATES = ["xd", "yd", "thetad", "psid", "phi_bd", "phi_fd"]


def simulate(out_csv, params, duration, period):
    """Runs snakeboard_sim with a gait whose rotor and pads run at different frequencies, so that the rotor and
    pad inertias and the axle distance all shape the motion; returns the CSV rows as numpy columns."""
    sim = os.path.join(tool_paths.BUILD_DIR, "tools", "snakeboard_sim", "snakeboard_sim")
    args = [sim, "--gait", "drive", "--a", "0.8,0.6,0.5", "--w", "2.3,1.1,1.7", "--phase", "0,0.4,0",
            "--duration", str(duration), "--dt", "0.001", "--output-period", str(period), "--csv", out_csv,
            "--initial", "0,0,0.3,0.2,0.05,0"]
    for name, value in params.items():
        args += ["--" + name, repr(value)]
    subprocess.run(args, check=True, capture_output=True, text=True, timeout=60)
    with open(out_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in ["t"] + COORDS + RATES}


def write_log(path, columns, position_noise, angle_noise, velocity_noise, rate_noise, seed=1):
    rng = np.random.default_rng(seed)
    q_sigma = [position_noise, position_noise] + [angle_noise] * 4
    qd_sigma = [velocity_noise, velocity_noise] + [rate_noise] * 4
    with lcm_log.LogWriter(path) as w:
        for k, t in enumerate(columns["t"]):
            m = ground_truth_t()
            m.utime = int(round(t * 1e6))
            m.step = k
            m.sample_seq = k
            m.board_planar = [columns[c][k] + rng.normal(0, s) for c, s in zip(COORDS, q_sigma)]
            m.board_planar_rate = [columns[c][k] + rng.normal(0, s) for c, s in zip(RATES, qd_sigma)]
            m.nq = m.nv = 0
            m.qpos, m.qvel = [], []
            w.write("SIM_GROUND_TRUTH", m.encode(), 1_000_000 + m.utime)
