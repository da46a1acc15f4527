"""Runs a scenario spec (tools/scenario/specs/loops/) with the real runner and judges it by its bounds
(tools/scenario/bounds.yaml): what the loops' cases and the mutation check share."""

import os
import subprocess
import tempfile

import tool_paths
from csb_tools import bounds

SCENARIO = os.path.join(tool_paths.BUILD_DIR, "tools", "scenario")
SPECS = os.path.join(tool_paths.SOURCE_DIR, "tools", "scenario", "specs", "loops")
CONTROLLER_CONFIG = os.path.join(tool_paths.SOURCE_DIR, "controller", "config", "controller.yaml")

# The cases: a spec (or a named scenario with arguments) and the bounds table entry that judges it.
CASES = {
    "off_reference": {"spec": "off_reference.yaml", "bounds": "off_reference"},
    "off_speed": {"spec": "off_speed.yaml", "bounds": "off_speed"},
    "shove_on_path": {"spec": "shove_on_path.yaml", "bounds": "shove_on_path"},
    "yaw_push": {"spec": "yaw_push.yaml", "bounds": "yaw_push"},
    "low_friction_patch": {"spec": "low_friction_patch.yaml", "bounds": "low_friction_patch"},
    "sinusoid_short": {"name": "sinusoid", "args": ["--duration", "4"], "bounds": "sinusoid_short"},
}


def run_case(case, out_dir, controller_config=None):
    """(exit code, metrics or None, broken bounds, runner output)."""
    c = CASES[case]
    argv = [SCENARIO] + (["--spec", os.path.join(SPECS, c["spec"])] if "spec" in c else [c["name"]])
    argv += c.get("args", []) + ["--out", out_dir, "--overwrite", "--no-plots", "--no-log", "--quiet"]
    if controller_config:
        argv += ["--controller-config", controller_config]
    done = subprocess.run(argv, capture_output=True, text=True, timeout=600)
    metrics = None
    path = os.path.join(out_dir, "metrics.json")
    if os.path.isfile(path):
        import json
        with open(path) as f:
            metrics = json.load(f)
    table = bounds.load()
    broken = bounds.violations(metrics, table[c["bounds"]]) if metrics is not None else ["no metrics.json"]
    if done.returncode not in (0, 1):
        broken.insert(0, f"runner exit {done.returncode}")
    return done.returncode, metrics, broken, done.stdout + done.stderr


def temp_dir(prefix):
    return tempfile.mkdtemp(prefix=prefix)
