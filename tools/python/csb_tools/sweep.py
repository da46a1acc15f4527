"""Scenario sweeps: the job list (one self-contained shell line per run), running it in parallel, and the table of
success rate and metrics per setting from each run's metrics.json. Behind tools/sweep."""

import csv
import itertools
import json
import math
import os
import shlex
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor, as_completed

from .channels import MPUDPM_PORTS

LCM_BASE_PORT = 7667
RUN_PORTS = 16  # ports of each run's mpudpm network, in blocks after the stack's 7667-8166
# Metrics summarised per setting: the mean over the runs that completed upright (a fallen run's figures describe a
# different run, and are reported apart: how many fell, and when); lists count by their largest item.
SUMMARY_METRICS = ["speed_rms_error_last_10s", "heading_rms_error", "path_error_rms", "pelvis_height_error_max",
                   "friction_ratio_max_true", "slip_events", "qp_fallbacks", "realtime_factor"]
RUN_COLUMNS = (["id", "scenario", "mu", "board_mass", "rolling_resistance", "speed", "slope", "noise", "seed", "exit_code", "success",
                "fell", "fall_time_s", "mean_speed_last_10s"] + SUMMARY_METRICS)


def plan(scenario, mus, noises, seeds, board_masses=(None,), speeds=(None,), slopes=(None,), crrs=(None,)):
    """Every combination as a setting dict with a run id; mu, board mass, speed, slope or rolling resistance None
    means the scenario's default."""
    runs = []
    combos = itertools.product(mus, board_masses, crrs, speeds, slopes, noises, seeds)
    for k, (mu, mass, crr, speed, slope, noise, seed) in enumerate(combos):
        name = f"{k:04d}_{scenario}_mu{mu if mu is not None else 'default'}"
        if mass is not None:
            name += f"_board{mass}kg"
        if crr is not None:
            name += f"_crr{crr}"
        if speed is not None:
            name += f"_speed{speed}"
        if slope is not None:
            name += f"_slope{slope}"
        runs.append({"id": f"{name}_noise{noise}_seed{seed}", "index": k, "scenario": scenario, "mu": mu,
                     "board_mass": mass, "rolling_resistance": crr, "speed": speed, "slope": slope, "noise": noise, "seed": seed})
    return runs


def run_lcm_url(index):
    """Run `index`'s own LCM network: the stack's transport (mpudpm) on a block of ports of its own, so that runs
    sharing a network namespace (netns off) never hear each other."""
    first = LCM_BASE_PORT + MPUDPM_PORTS + RUN_PORTS * (index % 3000)
    return f"mpudpm://239.255.76.67:{first}?ttl=0&nports={RUN_PORTS}"


def job_line(run, out_dir, root, build, duration, netns=True, extra_args=()):
    """The shell line of one run: the scenario runner in its own network namespace (tests/run_in_netns.sh) and on
    its own LCM port, its output in the run's directory and its exit code in exit_code. Absolute paths only, so
    the line runs from any directory and on any host that has the same paths."""
    run_dir = os.path.join(os.path.abspath(out_dir), "runs", run["id"])
    url = run_lcm_url(run["index"])
    cmd = [os.path.join(build, "tools", "scenario"), run["scenario"], "--out", run_dir, "--seed", str(run["seed"]),
           "--lcm-url", url, "--no-plots", "--no-log", "--quiet", "--overwrite"]  # the run's dir holds sweep.log
    if netns:
        cmd.insert(0, os.path.join(root, "tests", "run_in_netns.sh"))
    if duration:
        cmd += ["--duration", repr(duration)]
    if run["mu"] is not None:
        cmd += ["--mu", repr(run["mu"])]
    if run.get("board_mass") is not None:
        cmd += ["--board-mass", repr(run["board_mass"])]
    if run.get("rolling_resistance") is not None:
        cmd += ["--rolling-resistance", repr(run["rolling_resistance"])]
    if run.get("speed") is not None:
        cmd += ["--speed", repr(run["speed"])]
    if run.get("slope") is not None:
        cmd += ["--slope", repr(run["slope"])]
    if run["noise"] == "off":
        cmd.append("--no-noise")
    if run.get("randomize") is not None:
        cmd += ["--randomize", str(run["randomize"])]
    cmd += list(extra_args)
    quoted_dir = shlex.quote(run_dir)
    return (f"mkdir -p {quoted_dir} && {{ {' '.join(shlex.quote(c) for c in cmd)} > {quoted_dir}/sweep.log 2>&1; "
            f"echo $? > {quoted_dir}/exit_code; }}")


def write_plan(out_dir, runs, lines):
    """jobs.json (the settings of every run, for --collect) and jobs.txt (one line per run)."""
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "jobs.json"), "w") as f:
        json.dump(runs, f, indent=1)
    with open(os.path.join(out_dir, "jobs.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")


def run_jobs(lines, runs, parallel, progress=sys.stderr):
    """Runs the lines with `parallel` at a time; one progress line per finished run."""
    start = time.monotonic()

    def one(i):
        t0 = time.monotonic()
        subprocess.run(["/bin/sh", "-c", lines[i]], check=False)
        return i, time.monotonic() - t0

    done = 0
    with ThreadPoolExecutor(max_workers=max(1, parallel)) as pool:
        futures = [pool.submit(one, i) for i in range(len(lines))]
        for future in as_completed(futures):
            i, seconds = future.result()
            done += 1
            print(f"sweep: [{done}/{len(lines)}] {runs[i]['id']}: {describe(runs[i]['dir'])} ({seconds:.0f} s, "
                  f"{time.monotonic() - start:.0f} s total)", file=progress, flush=True)


def describe(run_dir):
    row = run_row({"id": "", "scenario": "", "mu": None, "board_mass": None, "noise": "", "seed": 0, "dir": run_dir})
    if row["success"]:
        return "success"
    if row["fell"] and row["exit_code"] == 1:
        return f"fell at {row['fall_time_s']} s"
    return f"failed (exit {row['exit_code']}, see {run_dir}/sweep.log)"


def read_exit_code(run_dir):
    try:
        with open(os.path.join(run_dir, "exit_code")) as f:
            return int(f.read().strip())
    except (OSError, ValueError):
        return -1   # never ran, or killed before it finished


def read_metrics(run_dir):
    try:
        with open(os.path.join(run_dir, "metrics.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def metric_value(metrics, key):
    """A number of metrics.json, None when absent or null (a window that never happened)."""
    value = metrics.get(key) if metrics else None
    if isinstance(value, list):
        numbers = [v for v in value if isinstance(v, (int, float)) and not isinstance(v, bool)]
        value = max(numbers) if numbers else None
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def run_row(run):
    """One run: a success is a run that exited 0, wrote metrics.json and did not fall (the runner exits 1 after a
    fall, with the report written)."""
    exit_code = read_exit_code(run["dir"])
    metrics = read_metrics(run["dir"])
    fell = bool(metrics.get("fell")) if metrics else None
    row = {"id": run["id"], "scenario": run["scenario"], "mu": run["mu"], "board_mass": run.get("board_mass"),
           "rolling_resistance": run.get("rolling_resistance"),
           "speed": run.get("speed"), "slope": run.get("slope"), "noise": run["noise"], "seed": run["seed"],
           "exit_code": exit_code, "success": exit_code == 0 and metrics is not None and fell is False,
           "fell": fell, "fall_time_s": metric_value(metrics, "fall_time_s"),
           "mean_speed_last_10s": metric_value(metrics, "mean_speed_last_10s")}
    for key in SUMMARY_METRICS:
        row[key] = metric_value(metrics, key)
    return row


def summarise(rows):
    """One row per setting (scenario, mu, board mass, noise): runs, successes, success rate, the falls apart (how
    many, the mean fall time), the runs that did not complete, and the mean of each metric over the successes."""
    groups = {}
    for row in rows:
        key = (row["scenario"], row["mu"], row["board_mass"], row.get("rolling_resistance"), row.get("speed"),
               row.get("slope"), row["noise"])
        groups.setdefault(key, []).append(row)
    table = []
    for (scenario, mu, mass, crr, speed, slope, noise), members in groups.items():
        fallen = [r for r in members if r["fell"] and r["exit_code"] == 1]
        out = {"scenario": scenario, "mu": mu, "board_mass": mass, "rolling_resistance": crr, "speed": speed, "slope": slope, "noise": noise,
               "runs": len(members), "successes": sum(r["success"] for r in members), "falls": len(fallen)}
        out["failed"] = out["runs"] - out["successes"] - out["falls"]
        out["success_rate"] = out["successes"] / out["runs"]
        out["seeds"] = " ".join(str(r["seed"]) for r in members)
        fall_times = [r["fall_time_s"] for r in fallen if r["fall_time_s"] is not None]
        out["fall_time_s_mean"] = sum(fall_times) / len(fall_times) if fall_times else None
        upright = [r for r in members if r["success"]]
        for key in SUMMARY_METRICS:
            values = [r[key] for r in upright if r[key] is not None and math.isfinite(r[key])]
            out[key] = sum(values) / len(values) if values else None
        table.append(out)
    return table


def fmt(value):
    if value is None:
        return ""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def write_csv(path, rows, columns):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for row in rows:
            w.writerow([fmt(row[c]) for c in columns])


def write_markdown(path, rows, columns, title):
    with open(path, "w") as f:
        f.write(f"# {title}\n\n| " + " | ".join(columns) + " |\n|" + "---|" * len(columns) + "\n")
        for row in rows:
            f.write("| " + " | ".join(fmt(row[c]) for c in columns) + " |\n")


SUMMARY_COLUMNS = (["scenario", "mu", "board_mass", "rolling_resistance", "speed", "slope", "noise", "runs", "successes", "success_rate",
                    "falls", "fall_time_s_mean", "failed", "seeds"] + SUMMARY_METRICS)


def collect(out_dir):
    """Reads jobs.json and every run's directory; writes runs.csv (one row per run), summary.csv and summary.md
    (one row per setting). Returns (run rows, summary rows)."""
    with open(os.path.join(out_dir, "jobs.json")) as f:
        runs = json.load(f)
    for run in runs:
        run["dir"] = os.path.join(out_dir, "runs", run["id"])
    rows = [run_row(r) for r in runs]
    table = summarise(rows)
    write_csv(os.path.join(out_dir, "runs.csv"), rows, RUN_COLUMNS)
    write_csv(os.path.join(out_dir, "summary.csv"), table, SUMMARY_COLUMNS)
    write_markdown(os.path.join(out_dir, "summary.md"), table, SUMMARY_COLUMNS,
                   f"Sweep of {', '.join(sorted({r['scenario'] for r in runs}))}: {len(rows)} runs")
    if runs and all(r.get("randomize") is not None for r in runs):
        from . import campaign  # a randomized campaign: its own tables besides the sweep's
        first = runs[0]
        campaign.write(out_dir, runs, first["root"], first["build"], first.get("reproduce_args", []))
    return rows, table


# Slurm: one array task per run, the tables gathered by a job that starts when every task has ended.

def slurm_array_script(out_dir, n_runs, extra_sbatch=()):
    """The array job's script: task i runs line i + 1 of jobs.txt (the same line a local sweep runs), its Slurm
    output in DIR/slurm/. Paths are absolute, so the script runs on any node that sees the same file system."""
    out_dir = os.path.abspath(out_dir)
    lines = ["#!/bin/sh", "#SBATCH --job-name=csb_sweep", f"#SBATCH --array=0-{n_runs - 1}",
             f"#SBATCH --output={os.path.join(out_dir, 'slurm', 'task_%a.out')}"]
    lines += [f"#SBATCH {arg}" for arg in extra_sbatch]
    lines += [f"line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" {shlex.quote(os.path.join(out_dir, 'jobs.txt'))})",
              'exec /bin/sh -c "$line"']
    return "\n".join(lines) + "\n"


def slurm_collect_script(out_dir, sweep_tool, extra_sbatch=()):
    """The gathering job: tools/sweep --collect DIR once the array has ended (whatever each task's exit)."""
    out_dir = os.path.abspath(out_dir)
    lines = ["#!/bin/sh", "#SBATCH --job-name=csb_sweep_collect",
             f"#SBATCH --output={os.path.join(out_dir, 'slurm', 'collect.out')}"]
    lines += [f"#SBATCH {arg}" for arg in extra_sbatch]
    lines.append(f"exec /usr/bin/python3 {shlex.quote(sweep_tool)} --collect {shlex.quote(out_dir)}")
    return "\n".join(lines) + "\n"


def sbatch(args):
    """Submits with sbatch --parsable; returns the job id. Raises RuntimeError with sbatch's words on failure."""
    try:
        done = subprocess.run(["sbatch", "--parsable"] + list(args), capture_output=True, text=True, check=False)
    except FileNotFoundError:
        raise RuntimeError("sbatch not found: is Slurm installed (slurm-client) and on PATH?")
    if done.returncode != 0:
        raise RuntimeError(f"sbatch {' '.join(args)} failed ({done.returncode}): {done.stderr.strip()}")
    return done.stdout.strip().split(";")[0]


def submit_slurm(out_dir, n_runs, sweep_tool, extra_sbatch=(), wait=False):
    """Writes DIR/slurm/array.sh and collect.sh and submits them, the second depending on the first
    (afterany). With wait, returns only when the tables are written. Returns (array job id, collect job id)."""
    slurm_dir = os.path.join(out_dir, "slurm")
    os.makedirs(slurm_dir, exist_ok=True)
    array_path = os.path.join(slurm_dir, "array.sh")
    collect_path = os.path.join(slurm_dir, "collect.sh")
    with open(array_path, "w") as f:
        f.write(slurm_array_script(out_dir, n_runs, extra_sbatch))
    with open(collect_path, "w") as f:
        f.write(slurm_collect_script(out_dir, sweep_tool, extra_sbatch))
    array_id = sbatch([array_path])
    collect_args = [f"--dependency=afterany:{array_id}"] + (["--wait"] if wait else []) + [collect_path]
    collect_id = sbatch(collect_args)
    return array_id, collect_id
