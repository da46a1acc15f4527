"""Randomized campaigns (tools/sweep SCENARIO --randomize N --seed S): N runs, each with its own model variation
drawn by the scenario runner (scenario --randomize DRAW), and their outcome: DIR/campaign.json, DIR/campaign.md and
DIR/campaign_failures.png (which parameters the failures share)."""

import json
import math
import os
import shlex

from . import bounds as bounds_table
from . import thrust_limit
from .sweep import SUMMARY_METRICS, metric_value, read_exit_code, read_metrics

DRAWS_PER_SEED = 10000  # run k of campaign seed S draws variation S * 10000 + k: campaigns of other seeds never share one
Z95 = 1.959963984540054

# The drawn parameters as the figure and the tables show them: name, how to read it off the variation, its draw
# range (docs/campaigns.md). Lists are summarised (the weakest motor, the mean body mass scale, ...).
PARAMETERS = [
    ("pad_friction", lambda v: v.get("pad_friction"), 0.5, 1.2),
    ("board_mass", lambda v: v.get("board_mass"), 2.0, 5.0),
    ("pad_offset", lambda v: v.get("pad_offset"), -0.005, 0.005),
    ("rolling_resistance", lambda v: v.get("rolling_resistance"), 0.002, 0.01),
    ("joint_damping_scale", lambda v: v.get("joint_damping_scale"), 0.5, 2.0),
    ("joint_friction_scale", lambda v: v.get("joint_friction_scale"), 0.5, 2.0),
    ("spring_stiffness_scale", lambda v: v.get("spring_stiffness_scale"), 0.85, 1.15),
    ("transport_delay", lambda v: v.get("transport_delay"), 0.0, 0.002),
    ("pelvis_com_x", lambda v: (v.get("pelvis_com_offset") or [None])[0], -0.02, 0.02),
    ("pelvis_com_y", lambda v: (v.get("pelvis_com_offset") or [None, None])[1], -0.02, 0.02),
    ("pelvis_com_z", lambda v: (v.get("pelvis_com_offset") or [None, None, None])[2], -0.02, 0.02),
    ("pelvis_mass_scale", lambda v: (v.get("body_mass_scale") or {}).get("pelvis"), 0.9, 1.1),
    ("body_mass_scale_mean", lambda v: mean(list((v.get("body_mass_scale") or {}).values())), 0.9, 1.1),
    ("motor_torque_scale_min", lambda v: min(v["motor_torque_scale"]) if v.get("motor_torque_scale") else None,
     0.9, 1.1),
    ("gyro_bias_x", lambda v: (v.get("gyro_bias") or [None])[0], -0.00873, 0.00873),
    ("gyro_bias_y", lambda v: (v.get("gyro_bias") or [None, None])[1], -0.00873, 0.00873),
    ("gyro_bias_z", lambda v: (v.get("gyro_bias") or [None, None, None])[2], -0.00873, 0.00873),
    ("encoder_offset_max", lambda v: max([abs(x) for x in (v.get("motor_encoder_offset") or []) +
                                          (v.get("joint_encoder_offset") or [])] or [None]), 0.0, 0.001745),
]


def mean(values):
    return sum(values) / len(values) if values else None


def draw_of(seed, k):
    return seed * DRAWS_PER_SEED + k


def plan(scenario, n, seed):
    """N runs of `scenario`, run k drawing variation draw_of(seed, k) and seeding the sensor noise with it too."""
    if not 1 <= n <= DRAWS_PER_SEED:
        raise ValueError(f"--randomize takes 1 to {DRAWS_PER_SEED} draws, not {n}")
    runs = []
    for k in range(n):
        draw = draw_of(seed, k)
        runs.append({"id": f"{k:04d}_{scenario}_draw{draw}", "index": k, "scenario": scenario, "mu": None,
                     "board_mass": None, "rolling_resistance": None, "speed": None, "slope": None, "noise": "on",
                     "seed": draw, "randomize": draw})
    return runs


def wilson(successes, n):
    """The 95 % Wilson score interval of a success rate (sound at 0 and n successes, unlike the normal one)."""
    if n == 0:
        return [None, None]
    p = successes / n
    denominator = 1 + Z95 ** 2 / n
    centre = (p + Z95 ** 2 / (2 * n)) / denominator
    half = Z95 * math.sqrt(p * (1 - p) / n + Z95 ** 2 / (4 * n * n)) / denominator
    # At 0 and n successes the interval ends exactly at 0 and 1 (the formula leaves a rounding error there).
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == n else min(1.0, centre + half)
    return [low, high]


def percentile(sorted_values, q):
    if not sorted_values:
        return None
    position = q * (len(sorted_values) - 1)
    low = math.floor(position)
    high = min(low + 1, len(sorted_values) - 1)
    return sorted_values[low] + (sorted_values[high] - sorted_values[low]) * (position - low)


def distribution(values):
    values = sorted(v for v in values if v is not None and math.isfinite(v))
    if not values:
        return {"n": 0, "mean": None, "min": None, "p05": None, "median": None, "p95": None, "max": None}
    return {"n": len(values), "mean": sum(values) / len(values), "min": values[0], "p05": percentile(values, 0.05),
            "median": percentile(values, 0.5), "p95": percentile(values, 0.95), "max": values[-1]}


def reproduce_command(run, root, build, extra_args):
    """The line that runs this one draw again, alone, with its report in reports/<id>."""
    cmd = [os.path.join(root, "tests", "run_in_netns.sh"), os.path.join(build, "tools", "scenario"), run["scenario"],
           "--randomize", str(run["randomize"]), "--seed", str(run["seed"]), "--out",
           os.path.join("reports", run["id"])] + list(extra_args)
    return " ".join(shlex.quote(c) for c in cmd)


def judge(run, scenario_bounds):
    """One run: completed, upright, within its scenario's bounds, and why not."""
    exit_code = read_exit_code(run["dir"])
    metrics = read_metrics(run["dir"])
    completed = metrics is not None and exit_code in (0, 1)
    upright = completed and exit_code == 0 and metrics.get("fell") is False
    broken = bounds_table.violations(metrics, scenario_bounds) if completed and scenario_bounds is not None else []
    if not completed:
        reason = f"did not complete (exit {exit_code}, see {run['dir']}/sweep.log)"
    elif not upright:
        reason = f"fell at {metric_value(metrics, 'fall_time_s')} s"
    elif broken:
        reason = "out of bounds: " + "; ".join(broken)
    else:
        reason = ""
    variation = (metrics or {}).get("variation")
    limit = thrust_limit.measure(run["dir"]) if upright and broken else None
    if limit is not None and limit["limited"]:
        reason += "; " + thrust_limit.describe(limit, (variation or {}).get("rolling_resistance"))
    return {"completed": completed, "upright": upright,
            "within_bounds": upright and scenario_bounds is not None and not broken, "reason": reason,
            "metrics": metrics, "variation": variation, "thrust_limit": limit}


def summarise(runs, root, build, extra_args, bounds_path=bounds_table.BOUNDS_FILE):
    table = bounds_table.load(bounds_path)
    scenario = runs[0]["scenario"] if runs else ""
    scenario_bounds = table.get(scenario)
    judged = [(run, judge(run, scenario_bounds)) for run in runs]
    n = len(runs)
    upright = sum(j["upright"] for _, j in judged)
    within = sum(j["within_bounds"] for _, j in judged)
    keys = list(SUMMARY_METRICS) + [k for k in (scenario_bounds or {}) if k not in SUMMARY_METRICS and k != "fell"]
    metrics = {key: distribution([bounds_table_value(j["metrics"], key) for _, j in judged if j["completed"]])
               for key in keys}
    failures = []
    for run, j in judged:
        if j["within_bounds"]:
            continue
        failures.append({"id": run["id"], "draw": run["randomize"], "upright": j["upright"], "reason": j["reason"],
                         "thrust_limit": j["thrust_limit"], "variation": j["variation"],
                         "variation_file": os.path.join(run["dir"], "variation.yaml"),
                         "command": reproduce_command(run, root, build, extra_args)})
    return {"scenario": scenario, "runs": n, "completed": sum(j["completed"] for _, j in judged), "upright": upright,
            "within_bounds": within, "upright_rate": upright / n if n else None, "upright_ci95": wilson(upright, n),
            "within_bounds_rate": within / n if n else None, "within_bounds_ci95": wilson(within, n),
            "bounds": scenario_bounds, "bounds_file": os.path.abspath(bounds_path), "metrics": metrics,
            "failures": failures,
            "thrust_limited_failures": sum(1 for f in failures if (f["thrust_limit"] or {}).get("limited")),
            "parameters": parameter_table(judged)}


def bounds_table_value(metrics, key):
    value = bounds_table.lookup(metrics or {}, key)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return metric_value(metrics, key) if metrics else None
    return float(value)


def parameter_table(judged):
    """Per drawn parameter: its position in its draw range (0 low end, 1 high end) over all runs and over the
    failed ones, the failures' mean against everyone's."""
    rows = []
    for name, read, low, high in PARAMETERS:
        every, failed = [], []
        for _, j in judged:
            v = j["variation"]
            value = read(v) if v else None
            if value is None:
                continue
            position = (value - low) / (high - low)
            every.append(position)
            if not j["within_bounds"]:
                failed.append(position)
        rows.append({"parameter": name, "range": [low, high], "mean_position_all": mean(every),
                     "mean_position_failures": mean(failed), "failures": len(failed)})
    return rows


def fmt(value, digits=3):
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def write_markdown(path, c):
    lines = [f"# Campaign of {c['scenario']}: {c['runs']} randomized runs", ""]
    rate = lambda r, ci: f"{fmt(100 * r, 3)} % (95 % CI {fmt(100 * ci[0], 3)}-{fmt(100 * ci[1], 3)} %)" \
        if r is not None else "-"
    lines += ["| | runs | rate |", "|---|---|---|",
              f"| upright | {c['upright']} of {c['runs']} | {rate(c['upright_rate'], c['upright_ci95'])} |",
              f"| within bounds | {c['within_bounds']} of {c['runs']} | "
              f"{rate(c['within_bounds_rate'], c['within_bounds_ci95'])} |", ""]
    lines += [f"Bounds ({c['bounds_file']}): " + (", ".join(f"{k} {v}" for k, v in (c["bounds"] or {}).items())
                                                    or "none for this scenario"), ""]
    lines += ["## Metrics over the completed runs", "", "| metric | n | mean | min | p05 | median | p95 | max |",
              "|---|---|---|---|---|---|---|---|"]
    for key, d in c["metrics"].items():
        lines.append(f"| {key} | {d['n']} | " + " | ".join(fmt(d[k]) for k in
                                                         ("mean", "min", "p05", "median", "p95", "max")) + " |")
    lines += ["", "## Failures", ""]
    if not c["failures"]:
        lines.append("None.")
    for f in c["failures"]:
        lines += [f"- **{f['id']}** ({'upright' if f['upright'] else 'not upright'}): {f['reason']}",
                  f"  `{f['command']}`"]
    if c["failures"]:
        lines += ["", f"{c['thrust_limited_failures']} of the {len(c['failures'])} failures rode upright with the "
                  "drive gait at its full thrust while short of the asked speed: the gait's thrust limit (the rotor's "
                  "acceleration and the pad swing the feet's grip on the pads allows; docs/controller.md, \"Limits on "
                  "the lossy board\") against the draw's losses, not the speed loop."]
    lines += ["", "## Which parameters the failures share", "",
              "Position in the draw range (0: low end, 1: high end); a parameter the failures share sits far from "
              "the runs' mean. Figure: campaign_failures.png.", "",
              "| parameter | range | all runs | failures |", "|---|---|---|---|"]
    for p in c["parameters"]:
        lines.append(f"| {p['parameter']} | {fmt(p['range'][0])} .. {fmt(p['range'][1])} | "
                     f"{fmt(p['mean_position_all'])} | {fmt(p['mean_position_failures'])} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def draw_figure(path, judged_parameters, c):
    """One row per parameter: every run's position in its range, the failures in red."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(figsize=(8, 0.35 * len(PARAMETERS) + 1.5))
    for row, (name, read, low, high) in enumerate(PARAMETERS):
        for variation, failed in judged_parameters:
            value = read(variation) if variation else None
            if value is None:
                continue
            ax.plot((value - low) / (high - low), row, "o", color="tab:red" if failed else "0.7",
                    markersize=6 if failed else 4, zorder=3 if failed else 2)
    ax.set_yticks(range(len(PARAMETERS)))
    ax.set_yticklabels([p[0] for p in PARAMETERS])
    ax.set_xlim(-0.05, 1.05)
    ax.set_xlabel("position in the draw range (0 low, 1 high)")
    ax.set_title(f"{c['scenario']}: {c['runs']} runs, {len(c['failures'])} failures (red)")
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def write(out_dir, runs, root, build, extra_args):
    """campaign.json, campaign.md and campaign_failures.png of the runs (each with its 'dir')."""
    c = summarise(runs, root, build, extra_args)
    with open(os.path.join(out_dir, "campaign.json"), "w") as f:
        json.dump(c, f, indent=1)
    write_markdown(os.path.join(out_dir, "campaign.md"), c)
    failed_ids = {f["id"] for f in c["failures"]}
    judged = [((read_metrics(r["dir"]) or {}).get("variation"), r["id"] in failed_ids) for r in runs]
    draw_figure(os.path.join(out_dir, "campaign_failures.png"), judged, c)
    return c
