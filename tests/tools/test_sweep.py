"""tools/sweep: a tiny real sweep (two short runs of the stand scenario in parallel) whose tables must agree with
each run's metrics.json, the job list for other hosts, and --collect re-reading runs that changed."""

import csv
import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import tool_paths

SWEEP = tool_paths.tool("sweep")
SCENARIO = os.path.join(tool_paths.BUILD_DIR, "tools", "scenario")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def success_from_run_dir(run_dir):
    with open(os.path.join(run_dir, "exit_code")) as f:
        exit_code = int(f.read())
    with open(os.path.join(run_dir, "metrics.json")) as f:
        metrics = json.load(f)
    return exit_code == 0 and metrics["fell"] is False


@unittest.skipUnless(os.access(SCENARIO, os.X_OK), "scenario runner not built")
class SweepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.dir.name, "sweep")
        cls.result = subprocess.run([SWEEP, "stand", "--seeds", "3,4", "--duration", "1.5", "--jobs", "2",
                                     "--out", cls.out, "--build", tool_paths.BUILD_DIR],
                                    capture_output=True, text=True, timeout=120)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_both_runs_reported_with_progress(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertIn("[1/2]", self.result.stderr)
        self.assertIn("[2/2]", self.result.stderr)

    def test_run_table_agrees_with_each_metrics_json(self):
        rows = read_csv(os.path.join(self.out, "runs.csv"))
        self.assertEqual(sorted(int(r["seed"]) for r in rows), [3, 4])
        for row in rows:
            run_dir = os.path.join(self.out, "runs", row["id"])
            with open(os.path.join(run_dir, "metrics.json")) as f:
                metrics = json.load(f)
            self.assertEqual(row["success"], "1" if success_from_run_dir(run_dir) else "0", row["id"])
            self.assertAlmostEqual(float(row["pelvis_height_error_max"]), metrics["pelvis_height_error_max"], places=3)
            self.assertEqual(row["scenario"], metrics["scenario"])

    def test_summary_has_one_row_per_setting_with_the_success_rate(self):
        rows = read_csv(os.path.join(self.out, "runs.csv"))
        summary = read_csv(os.path.join(self.out, "summary.csv"))
        self.assertEqual(len(summary), 1)
        successes = sum(r["success"] == "1" for r in rows)
        self.assertEqual(int(summary[0]["runs"]), 2)
        self.assertEqual(int(summary[0]["successes"]), successes)
        self.assertAlmostEqual(float(summary[0]["success_rate"]), successes / 2)
        with open(os.path.join(self.out, "summary.md")) as f:
            markdown = f.read()
        # mu, board mass, rolling resistance, speed and slope empty: the scenario's own
        self.assertRegex(markdown, r"\| stand \|  \|  \|  \|  \|  \| on \| 2 \| %d \|" % successes)

    def test_collect_reads_a_changed_run(self):
        copy = os.path.join(self.dir.name, "copy")
        shutil.copytree(self.out, copy)
        rows = read_csv(os.path.join(copy, "runs.csv"))
        fallen = os.path.join(copy, "runs", rows[0]["id"], "metrics.json")
        with open(fallen) as f:
            metrics = json.load(f)
        # As the runner reports a fall: exit 1, the report written; its figures are not the upright runs'.
        metrics["fell"], metrics["fall_time_s"], metrics["pelvis_height_error_max"] = True, 0.7, 99.0
        with open(fallen, "w") as f:
            json.dump(metrics, f)
        with open(os.path.join(copy, "runs", rows[0]["id"], "exit_code"), "w") as f:
            f.write("1\n")
        result = subprocess.run([SWEEP, "--collect", copy], capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 0, result.stderr)
        changed = {r["id"]: r for r in read_csv(os.path.join(copy, "runs.csv"))}
        self.assertEqual(changed[rows[0]["id"]]["success"], "0")
        self.assertEqual(changed[rows[0]["id"]]["fall_time_s"], "0.7")
        before = sum(r["success"] == "1" for r in rows)
        summary = read_csv(os.path.join(copy, "summary.csv"))[0]
        self.assertEqual(int(summary["successes"]), before - 1)
        self.assertEqual(int(summary["falls"]), 1)
        self.assertEqual(float(summary["fall_time_s_mean"]), 0.7)
        # The fallen run is apart: the mean is the other run's value alone (or absent if it fell too).
        other = changed[rows[1]["id"]]
        if other["success"] == "1":
            self.assertAlmostEqual(float(summary["pelvis_height_error_max"]),
                                   float(other["pelvis_height_error_max"]), places=3)
        else:
            self.assertEqual(summary["pelvis_height_error_max"], "")


@unittest.skipUnless(os.access(SCENARIO, os.X_OK), "scenario runner not built")
class SweepJobListTest(unittest.TestCase):
    def test_one_self_contained_line_per_setting(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "plan")
            result = subprocess.run([SWEEP, "velocity", "--mu", "0.5,0.8", "--board-mass", "3.3,6.6", "--noise",
                                     "on,off", "--seeds", "1,2,3", "--out", out, "--build", tool_paths.BUILD_DIR,
                                     "--print-jobs"], capture_output=True, text=True, timeout=60)
            self.assertEqual(result.returncode, 0, result.stderr)
            lines = result.stdout.strip().splitlines()
            self.assertEqual(len(lines), 2 * 2 * 2 * 3)
            ports = {re.search(r":(\d+)\?ttl=0", line)[1] for line in lines}
            self.assertEqual(len(ports), len(lines), "every run on its own LCM port")
            self.assertEqual(sum("--no-noise" in line for line in lines), 12)
            self.assertEqual(sum("--mu 0.5 " in line for line in lines), 12)
            self.assertEqual(sum("--board-mass 6.6 " in line for line in lines), 12)
            for line in lines:
                self.assertIn("run_in_netns.sh", line)
                self.assertTrue(os.path.isabs(line.split()[2]), line)
            self.assertFalse(os.path.exists(os.path.join(out, "runs")), "--print-jobs runs nothing")
            with open(os.path.join(out, "jobs.json")) as f:
                self.assertEqual(len(json.load(f)), len(lines))

    def test_speed_and_slope_are_axes_of_the_envelope(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "plan")
            result = subprocess.run([SWEEP, "incline", "--speed", "0.3,0.5", "--slope=-0.01,0.0,0.01", "--out", out,
                                     "--build", tool_paths.BUILD_DIR, "--print-jobs"],
                                    capture_output=True, text=True, timeout=60)
            self.assertEqual(result.returncode, 0, result.stderr)
            lines = result.stdout.strip().splitlines()
            self.assertEqual(len(lines), 2 * 3)
            self.assertEqual(sum("--speed 0.5 " in line for line in lines), 3)
            self.assertEqual(sum("--slope -0.01 " in line for line in lines), 2)

    def test_bad_noise_value_is_refused(self):
        result = subprocess.run([SWEEP, "stand", "--noise", "loud", "--print-jobs", "--build", tool_paths.BUILD_DIR],
                                capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 2)
        self.assertIn("--noise", result.stderr)


if __name__ == "__main__":
    unittest.main()
