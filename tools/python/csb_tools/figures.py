"""Paper-style figures of a scenario report (timeseries.csv + metrics.json).

Each figure function draws what the run has and returns the PNG path, or None when the run lacks the columns;
a short or stand-only run still gets every figure its columns allow.
"""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .report import unwrap  # noqa: E402

BOARD_HALF_LENGTH = 0.2   # m, board centre to each axle (the simplified model's l)
BOARD_HALF_WIDTH = 0.1    # m, half the track of the wheels, for drawing only
BOARDS_DRAWN = 12
FOOT_NAMES = ("left toe", "left heel", "right toe", "right heel")
DPI = 120


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def _finite(a):
    return a[np.isfinite(a)]


def _board_outline(x, y, theta):
    """Corners of the board's rectangle (closed), world frame."""
    c, s = math.cos(theta), math.sin(theta)
    corners = [(BOARD_HALF_LENGTH, BOARD_HALF_WIDTH), (-BOARD_HALF_LENGTH, BOARD_HALF_WIDTH),
               (-BOARD_HALF_LENGTH, -BOARD_HALF_WIDTH), (BOARD_HALF_LENGTH, -BOARD_HALF_WIDTH),
               (BOARD_HALF_LENGTH, BOARD_HALF_WIDTH)]
    return [x + c * u - s * v for u, v in corners], [y + s * u + c * v for u, v in corners]


def fall_time(report):
    """The run's fall time from metrics.json, None when it stayed up."""
    t = report.metrics.get("fall_time_s")
    return float(t) if report.metrics.get("fell") and isinstance(t, (int, float)) else None


def _mark_fall(ax, report, color="0.5"):
    """Shades what came after the fall: the report's figures stop there (metrics.json's after_fall is apart)."""
    t = fall_time(report)
    if t is None:
        return
    ax.axvline(t, color=color, linestyle="-.", linewidth=1, label=f"fell at {t:.2f} s")
    ax.axvspan(t, ax.get_xlim()[1], color=color, alpha=0.15, linewidth=0)


def path_figure(report, out_dir):
    """Board centre in the ground plane, the board drawn at intervals (front axle marked), the desired lateral path
    x_d(y) when there is one, the estimator's track, and the obstacles. A run mostly along y is drawn with y across
    the page, as the paper draws its obstacle course."""
    c = report.columns
    if not report.has("x", "y") or report.rows == 0:
        return None
    along_y = np.nanmax(c["y"]) - np.nanmin(c["y"]) > 2 * (np.nanmax(c["x"]) - np.nanmin(c["x"]))

    def page(x, y):
        return (y, x) if along_y else (x, y)

    fig, ax = plt.subplots(figsize=(9, 4.5) if along_y else (6, 6))
    ax.plot(*page(c["x"], c["y"]), color="C0", label="board centre (truth)")
    if report.has("est_x", "est_y") and np.isfinite(c["est_x"]).any():
        ax.plot(*page(c["est_x"], c["est_y"]), color="C0", linestyle=":", label="estimate")
    if report.has("x_d") and np.isfinite(c["x_d"]).any() and np.ptp(_finite(c["x_d"])) > 1e-6:
        ax.plot(*page(c["x_d"], c["y"]), color="k", linestyle="--", label="desired path")
    planned = report.planned_path()
    if planned is not None:
        ax.plot(*page(*planned), color="k", linestyle="--", linewidth=1.0, label="path (planned or given)")
    if report.has("theta"):
        for i in np.unique(np.linspace(0, report.rows - 1, BOARDS_DRAWN).astype(int)):
            x, y, theta = c["x"][i], c["y"][i], c["theta"][i]
            if not np.isfinite([x, y, theta]).all():
                continue
            ax.plot(*page(*_board_outline(x, y, theta)), color="C1", linewidth=0.8)
            front = page(x + BOARD_HALF_LENGTH * math.cos(theta), y + BOARD_HALF_LENGTH * math.sin(theta))
            ax.plot(*front, marker="o", markersize=2.5, color="C1")
    for k, (ox, oy, r) in enumerate(report.obstacles()):
        ax.add_patch(plt.Circle(page(ox, oy), r, color="C3", alpha=0.6, label="obstacle" if k == 0 else None))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("y [m]" if along_y else "x [m]")
    ax.set_ylabel("x [m]" if along_y else "y [m]")
    ax.set_title(f"Path ({report.metrics.get('scenario', report.name)})")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return _save(fig, os.path.join(out_dir, "path.png"))


def speed_figure(report, out_dir):
    """Fig. 5: board speed against the desired speed. Speed is signed, along the board's heading, forward positive
    (ground truth: xd cos(theta) + yd sin(theta)): a board rolling backwards reads below zero."""
    c = report.columns
    if not report.has("t", "speed") or report.rows == 0:
        return None
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(c["t"], c["speed"], label="speed")
    if report.has("speed_d"):
        ax.plot(c["t"], c["speed_d"], "k--", label="desired")
    if report.has("est_speed"):
        ax.plot(c["t"], c["est_speed"], color="C2", linestyle=":", label="estimate")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("speed along the heading [m/s]")
    ax.axhline(0.0, color="k", linewidth=0.5)
    _mark_fall(ax, report)
    _title_with(ax, "Speed", report, "speed_rms_error_last_10s", "rms error, last 10 s: {:.3f} m/s")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return _save(fig, os.path.join(out_dir, "speed.png"))


def heading_figure(report, out_dir):
    """Fig. 6: board heading against the desired heading, both unwrapped, desired shifted by whole turns."""
    c = report.columns
    if not report.has("t", "theta") or report.rows == 0:
        return None
    theta = unwrap(c["theta"])
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(c["t"], theta, label="heading")
    if report.has("heading_d"):
        desired = unwrap(c["heading_d"])
        both = np.isfinite(theta) & np.isfinite(desired)
        if both.any():
            i = np.argmax(both)
            desired = desired + 2 * math.pi * round((theta[i] - desired[i]) / (2 * math.pi))
        ax.plot(c["t"], desired, "k--", label="desired")
    if report.has("est_theta"):
        ax.plot(c["t"], unwrap(c["est_theta"]), color="C2", linestyle=":", label="estimate")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("heading [rad]")
    _mark_fall(ax, report)
    _title_with(ax, "Heading", report, "heading_rms_error", "rms error: {:.3f} rad")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return _save(fig, os.path.join(out_dir, "heading.png"))


def friction_figure(report, out_dir, no_lean=None):
    """Fig. 8: friction ratio |f_t|/f_n of each foot point with the friction coefficient. With a second (no-lean)
    report, the true ratios of both runs on the same axes; otherwise true and the controller's solved ratio."""
    c = report.columns
    if not report.has("t", "fr_true_0") or report.rows == 0:
        return None
    fig, axes = plt.subplots(4, 1, figsize=(7, 8), sharex=True)
    mu = report.mu()
    tops = []
    for i, ax in enumerate(axes):
        if no_lean is None:
            tops += _trace(ax, c["t"], c[f"fr_true_{i}"], "simulated", "C0")
            if report.has(f"fr_solved_{i}"):
                tops += _trace(ax, c["t"], c[f"fr_solved_{i}"], "QP solution", "C2", "--")
        else:
            tops += _trace(ax, c["t"], c[f"fr_true_{i}"], "lean", "C0")
            if no_lean.has("t", f"fr_true_{i}"):
                n = no_lean.columns
                tops += _trace(ax, n["t"], n[f"fr_true_{i}"], "no lean", "C3")
        if mu is not None:
            ax.axhline(mu, color="k", linestyle="--", linewidth=1, label=f"mu = {mu:g}")
        _mark_fall(ax, report)
        if no_lean is not None:
            _mark_fall(ax, no_lean, color="C3")
        ax.set_ylabel(f"{FOOT_NAMES[i]}\n|f_t|/f_n", fontsize=8)
        ax.grid(True, alpha=0.3)
    # Near lift-off f_n -> 0 and the ratio shoots up; keep the axis on the range that matters around mu.
    top = max(tops) if tops else 1.0
    limit = max(1.5 * mu, min(top, 3 * mu)) if mu else top
    for ax in axes:
        ax.set_ylim(0, limit * 1.05 if limit > 0 else 1.0)
    axes[0].legend(loc="upper right", fontsize=7, ncol=3)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title("Friction ratio per foot point" + (" (lean vs no lean)" if no_lean else ""))
    name = "friction_lean_vs_nolean.png" if no_lean is not None else "friction.png"
    return _save(fig, os.path.join(out_dir, name))


def _trace(ax, t, values, label, color, style="-"):
    ax.plot(t, values, color=color, linestyle=style, linewidth=0.9, label=label)
    finite = _finite(values)
    return [float(np.percentile(finite, 99))] if finite.size else []


def pads_figure(report, out_dir):
    """Pad angles phi_b, phi_f and the rotor angle psi."""
    c = report.columns
    names = [n for n in ("phi_b", "phi_f", "psi") if n in c]
    if "t" not in c or not names or report.rows == 0:
        return None
    fig, ax = plt.subplots(figsize=(7, 3.5))
    labels = {"phi_b": "phi_b (back pad)", "phi_f": "phi_f (front pad)", "psi": "psi (rotor)"}
    for n in names:
        ax.plot(c["t"], c[n], label=labels[n])
    ax.set_xlabel("t [s]")
    ax.set_ylabel("angle [rad]")
    ax.set_title("Pad angles and rotor")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return _save(fig, os.path.join(out_dir, "pads.png"))


def pelvis_figure(report, out_dir):
    """Pelvis height and tilt: the balance controller's job."""
    c = report.columns
    if not report.has("t", "pelvis_z") or report.rows == 0:
        return None
    fig, (ax_z, ax_tilt) = plt.subplots(2, 1, figsize=(7, 4.5), sharex=True)
    ax_z.plot(c["t"], c["pelvis_z"])
    ax_z.set_ylabel("pelvis height [m]")
    ax_z.grid(True, alpha=0.3)
    ax_z.set_title("Pelvis" + (" (fell)" if report.metrics.get("fell") else ""))
    if report.has("tilt"):
        ax_tilt.plot(c["t"], c["tilt"], color="C1")
    ax_tilt.set_ylabel("tilt [rad]")
    ax_tilt.set_xlabel("t [s]")
    ax_tilt.grid(True, alpha=0.3)
    return _save(fig, os.path.join(out_dir, "pelvis.png"))


def gait_figure(report, out_dir):
    """The riding commands: lean angle, gait amplitude and offset, turn curvature."""
    c = report.columns
    names = [n for n in ("lean", "gait_amplitude", "gait_offset", "curvature") if n in c]
    if "t" not in c or not names or report.rows == 0:
        return None
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 1.6 * len(names) + 0.8), sharex=True, squeeze=False)
    units = {"lean": "rad", "gait_amplitude": "rad", "gait_offset": "rad", "curvature": "1/m"}
    for ax, n in zip(axes[:, 0], names):
        ax.plot(c["t"], c[n])
        ax.set_ylabel(f"{n}\n[{units[n]}]", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[0, 0].set_title("Gait and lean")
    axes[-1, 0].set_xlabel("t [s]")
    return _save(fig, os.path.join(out_dir, "gait.png"))


def torque_figure(report, out_dir):
    """Motor torques, left leg above right (motor order of robot_output_t)."""
    c = report.columns
    if not report.has("t", "tau_0") or report.rows == 0:
        return None
    motors = ("hip roll", "hip yaw", "hip pitch", "knee", "foot")
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for leg, ax in enumerate(axes):
        for m, motor in enumerate(motors):
            k = 5 * leg + m
            if f"tau_{k}" in c:
                ax.plot(c["t"], c[f"tau_{k}"], linewidth=0.8, label=motor)
        ax.set_ylabel(("left" if leg == 0 else "right") + " [N m]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=7, ncol=5)
    axes[0].set_title("Motor torques")
    axes[-1].set_xlabel("t [s]")
    return _save(fig, os.path.join(out_dir, "torques.png"))


def latency_figure(report, out_dir):
    """Sample-to-command latency (sim_bridge: a sample published -> its command received), a histogram of every
    answered sample, with the report's percentiles marked."""
    path = os.path.join(report.directory, "latency_histogram.csv")
    if not os.path.isfile(path):
        return None
    data = np.genfromtxt(path, delimiter=",", names=True, ndmin=1)
    if data.size == 0:
        return None
    low, high, count = data["low_us"], data["high_us"], data["count"]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.bar(low, count, width=high - low, align="edge", color="tab:blue", linewidth=0)
    latency = report.metrics.get("sample_to_command_latency_us") or {}
    for key, color in (("p50", "tab:green"), ("p90", "tab:orange"), ("p99", "tab:red"), ("max", "black")):
        value = latency.get(key)
        if isinstance(value, (int, float)):
            ax.axvline(value, color=color, linewidth=1, linestyle="--", label=f"{key} {value:.0f} us")
    ax.set_xscale("symlog", linthresh=1000)
    ax.set_yscale("log")
    ax.set_xlabel("sample published -> command received [us]")
    ax.set_ylabel("samples")
    ax.set_title(f"Sample-to-command latency ({int(count.sum())} samples)")
    ax.legend(loc="upper right", fontsize=7)
    ax.grid(True, alpha=0.3)
    return _save(fig, os.path.join(out_dir, "latency.png"))


def _title_with(ax, title, report, key, fmt):
    value = report.metrics.get(key)
    ax.set_title(title + (f" ({fmt.format(value)})" if isinstance(value, (int, float)) else ""))


SINGLE_RUN_FIGURES = (path_figure, speed_figure, heading_figure, friction_figure, pads_figure, pelvis_figure,
                      gait_figure, torque_figure, latency_figure)


def draw_report(report, out_dir, no_lean=None):
    """Every figure of one report (and the lean/no-lean comparison when given); returns the written paths."""
    written = [f(report, out_dir) for f in SINGLE_RUN_FIGURES]
    if no_lean is not None:
        written.append(friction_figure(report, out_dir, no_lean))
    return [p for p in written if p]
