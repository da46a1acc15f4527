"""tools/sweep --slurm on a single-node Slurm brought up from Debian's packages: a 4-run sweep (stand, two seeds,
noise on and off) goes through an array job and a gathering job, and its tables match a local run of the same 4
runs (every column but the wall-clock real-time factor: lockstep runs are deterministic)."""

import csv
import os
import subprocess
import tempfile
import unittest

import slurm_single_node
import tool_paths

SWEEP = tool_paths.tool("sweep")
SCENARIO = os.path.join(tool_paths.BUILD_DIR, "tools", "scenario")
SWEEP_ARGS = ["stand", "--seeds", "1,2", "--noise", "on,off", "--duration", "1.0", "--build", tool_paths.BUILD_DIR]
WALL_CLOCK_COLUMNS = {"realtime_factor"}


def read_rows(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if k not in WALL_CLOCK_COLUMNS} for row in csv.DictReader(f)]


class SweepThroughSlurmTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        missing = slurm_single_node.missing_programs()
        if missing:
            raise AssertionError(f"Slurm is not installed ({', '.join(missing)} missing): run tools/setup")
        assert os.access(SCENARIO, os.X_OK), f"no scenario runner at {SCENARIO}"
        cls.dir = tempfile.TemporaryDirectory()
        cls.slurm = slurm_single_node.SingleNodeSlurm(os.path.join(cls.dir.name, "slurm"))
        try:
            cls.slurm.start()
            cls.slurm_out = os.path.join(cls.dir.name, "through_slurm")
            cls.submitted = subprocess.run([SWEEP] + SWEEP_ARGS + ["--out", cls.slurm_out, "--slurm", "--slurm-wait"],
                                           capture_output=True, text=True, timeout=300, env=cls.slurm.env)
        finally:
            cls.slurm.stop()
        cls.local_out = os.path.join(cls.dir.name, "local")
        cls.local = subprocess.run([SWEEP] + SWEEP_ARGS + ["--out", cls.local_out, "--jobs", "2"],
                                   capture_output=True, text=True, timeout=300)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_the_sweep_went_through_an_array_job_of_four_tasks(self):
        self.assertEqual(self.submitted.returncode, 0, self.submitted.stderr + self.slurm.logs())
        self.assertIn("submitted to Slurm: array job", self.submitted.stderr)
        outputs = sorted(os.listdir(os.path.join(self.slurm_out, "slurm")))
        self.assertEqual([o for o in outputs if o.startswith("task_")],
                         ["task_0.out", "task_1.out", "task_2.out", "task_3.out"])
        self.assertIn("collect.out", outputs)

    def test_every_run_completed_upright(self):
        rows = read_rows(os.path.join(self.slurm_out, "runs.csv"))
        self.assertEqual(len(rows), 4)
        for row in rows:
            self.assertEqual(row["exit_code"], "0", row["id"])
            self.assertEqual(row["success"], "1", row["id"])

    def test_tables_match_a_local_run_of_the_same_runs(self):
        self.assertEqual(self.local.returncode, 0, self.local.stderr)
        self.assertEqual(read_rows(os.path.join(self.slurm_out, "runs.csv")),
                         read_rows(os.path.join(self.local_out, "runs.csv")))
        slurm_summary = read_rows(os.path.join(self.slurm_out, "summary.csv"))
        self.assertEqual(len(slurm_summary), 2)  # noise on, noise off
        self.assertEqual(slurm_summary, read_rows(os.path.join(self.local_out, "summary.csv")))


if __name__ == "__main__":
    unittest.main()
