"""tools/run_summary (tools/main_job's last lines): an upright run, a fallen one with its fall time, and null
windows that read n/a, never 0; metrics.json is left as it was."""

import json
import os
import subprocess
import tempfile
import unittest

import tool_paths
from csb_tools import run_summary

UPRIGHT = {
    "scenario": "velocity", "fell": False, "fall_time_s": None, "duration_s": 30.0, "desired_speed": 0.5,
    "mean_speed_last_10s": 0.487, "speed_rms_error_last_10s": 0.031, "rise_time_s": 6.25, "heading_rms_error": 0.042,
    "path_error_rms": 0.118, "lateral_drift_max": 0.21, "path_points": 0, "missed_deadlines": 0,
    "realtime_factor": 0.61, "sample_to_command_latency_us": {"samples": 60000, "p50": 412, "p90": 610, "p99": 1180,
                                                              "max": 5120},
    "after_fall": None}

# Fell at 4.2 s: shorter than the 10 s window, speed never rose, no latency histogram.
FALLEN = dict(UPRIGHT, scenario="push", fell=True, fall_time_s=4.2, duration_s=5.2, mean_speed_last_10s=None,
              speed_rms_error_last_10s=None, rise_time_s=None, sample_to_command_latency_us=None,
              after_fall={"slip_events": 3})


def write(directory, metrics, figures=("path.png", "speed.png")):
    with open(os.path.join(directory, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=2)
    for name in figures:
        open(os.path.join(directory, name), "wb").close()


class RunSummaryTest(unittest.TestCase):
    def test_upright_run_gives_the_speed_held_its_error_the_path_error_and_the_latency(self):
        with tempfile.TemporaryDirectory() as d:
            write(d, UPRIGHT)
            lines = run_summary.summarize_dir(d)
        text = "\n".join(lines)
        self.assertLessEqual(len(lines), 10)
        self.assertIn("velocity: stayed upright (30.0 s simulated", lines[0])
        self.assertIn("0.487 m/s held over the last 10 s (desired 0.500 m/s), rms error 0.031 m/s", text)
        self.assertIn("rise time 6.25 s", text)
        self.assertIn("heading rms error 0.042 rad; path error rms 0.118 m", text)
        self.assertIn("p50 412 us, p99 1180 us, max 5120 us; missed deadlines 0", text)
        self.assertIn(f"figures: path.png, speed.png in {d}", text)
        self.assertIn(os.path.join(d, "metrics.json"), lines[-1])

    def test_fallen_run_says_when_and_null_windows_read_na_not_zero(self):
        with tempfile.TemporaryDirectory() as d:
            write(d, FALLEN, figures=())
            lines = run_summary.summarize_dir(d)
        text = "\n".join(lines)
        self.assertIn("push: FELL at 4.20 s", lines[0])
        self.assertIn("before the fall", lines[0])
        self.assertIn("speed: n/a held over the last 10 s", text)
        self.assertIn("rms error n/a; rise time n/a", text)
        self.assertIn("sample-to-command latency: n/a", text)
        self.assertIn("after_fall", text)
        self.assertIn("figures: none", text)
        self.assertNotIn(" 0.000", text)

    def test_the_script_prints_the_summary_and_leaves_metrics_json_whole(self):
        with tempfile.TemporaryDirectory() as d:
            write(d, UPRIGHT)
            with open(os.path.join(d, "metrics.json")) as f:
                before = f.read()
            out = subprocess.run([os.path.join(tool_paths.SOURCE_DIR, "tools", "run_summary"), d], check=True,
                                 capture_output=True, text=True).stdout
            with open(os.path.join(d, "metrics.json")) as f:
                self.assertEqual(f.read(), before)
            self.assertEqual(out.splitlines(), run_summary.summarize(UPRIGHT, d))

    def test_a_directory_without_metrics_is_exit_2(self):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run([os.path.join(tool_paths.SOURCE_DIR, "tools", "run_summary"), d], capture_output=True,
                               text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("metrics.json", r.stderr)


if __name__ == "__main__":
    unittest.main()
