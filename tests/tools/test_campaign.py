"""tools/sweep SCENARIO --randomize N: a 6-draw campaign of short velocity runs, two at a time. campaign.json's keys
and counts against the runs' own metrics.json and variation.yaml, its rates and intervals, a failure's command
reproducing that run alone (lockstep: the same figures), and the arguments a campaign refuses."""

import json
import os
import shlex
import subprocess
import sys
import tempfile
import unittest

import yaml

import tool_paths

SWEEP = tool_paths.tool("sweep")
SCENARIO = os.path.join(tool_paths.BUILD_DIR, "tools", "scenario")
DRAWS = 6


class CampaignTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        assert os.access(SCENARIO, os.X_OK), f"no scenario runner at {SCENARIO}"
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "campaign")
        cls.done = subprocess.run([SWEEP, "velocity", "--randomize", str(DRAWS), "--seed", "3", "--duration", "2",
                                   "--jobs", "2", "--no-netns", "--out", cls.out, "--build", tool_paths.BUILD_DIR],
                                  capture_output=True, text=True, timeout=600)
        with open(os.path.join(cls.out, "campaign.json")) as f:
            cls.c = json.load(f)
        with open(os.path.join(cls.out, "jobs.json")) as f:
            cls.jobs = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_keys_and_counts(self):
        c = self.c
        for key in ("runs", "upright", "within_bounds", "upright_rate", "upright_ci95", "within_bounds_rate",
                    "within_bounds_ci95", "metrics", "failures", "bounds", "parameters"):
            self.assertIn(key, c)
        self.assertEqual(c["runs"], DRAWS)
        self.assertEqual(c["completed"], DRAWS, self.done.stderr)
        upright = sum(1 for j in self.jobs if self.run_metrics(j)["fell"] is False)
        self.assertEqual(c["upright"], upright)
        self.assertLessEqual(c["within_bounds"], c["upright"])
        self.assertEqual(len(c["failures"]), DRAWS - c["within_bounds"])
        # 2 s runs have no 10 s speed window: velocity's bounds cannot hold, and every run is a failure.
        self.assertEqual(c["within_bounds"], 0)
        self.assertEqual(c["bounds"]["speed_rms_error_last_10s"], {"max": 0.04})
        for rate, ci, count in ((c["upright_rate"], c["upright_ci95"], c["upright"]),
                                (c["within_bounds_rate"], c["within_bounds_ci95"], c["within_bounds"])):
            self.assertAlmostEqual(rate, count / DRAWS)
            self.assertTrue(0.0 <= ci[0] <= rate <= ci[1] <= 1.0, (rate, ci))
        # Wilson's interval at 0 of 6: [0, 0.390].
        self.assertAlmostEqual(c["within_bounds_ci95"][1], 0.3903, places=3)
        realtime = c["metrics"]["realtime_factor"]
        self.assertEqual(realtime["n"], DRAWS)
        self.assertTrue(realtime["min"] <= realtime["median"] <= realtime["max"])

    def run_metrics(self, job):
        with open(os.path.join(self.out, "runs", job["id"], "metrics.json")) as f:
            return json.load(f)

    def test_every_run_drew_its_own_variation_and_recorded_it(self):
        seen = set()
        for job in self.jobs:
            with open(os.path.join(self.out, "runs", job["id"], "variation.yaml")) as f:
                file_variation = yaml.safe_load(f)
            recorded = self.run_metrics(job)["variation"]
            self.assertEqual(recorded["seed"], job["randomize"])
            self.assertEqual(file_variation["board_mass"], recorded["board_mass"])
            self.assertTrue(2.0 <= recorded["board_mass"] <= 5.0)
            self.assertEqual(len(recorded["motor_torque_scale"]), 10)
            seen.add(recorded["board_mass"])
        self.assertEqual(len(seen), DRAWS, "each draw its own board")

    def test_failures_name_the_variation_and_a_command_that_reproduces_the_run(self):
        failure = self.c["failures"][0]
        self.assertIn("speed_rms_error_last_10s null", failure["reason"])
        self.assertEqual(failure["variation"]["seed"], failure["draw"])
        argv = shlex.split(failure["command"])
        self.assertIn("--randomize", argv)
        self.assertIn(str(failure["draw"]), argv)
        with tempfile.TemporaryDirectory() as alone:
            done = subprocess.run(argv + ["--no-plots", "--no-log", "--quiet"], cwd=alone, capture_output=True,
                                  text=True, timeout=300)
            self.assertIn(done.returncode, (0, 1), done.stderr)
            with open(os.path.join(alone, "reports", failure["id"], "metrics.json")) as f:
                again = json.load(f)
        job = next(j for j in self.jobs if j["id"] == failure["id"])
        first = self.run_metrics(job)
        self.assertEqual(again["variation"], first["variation"])
        for key in ("pelvis_height_error_max", "lateral_drift_max", "fell"):
            self.assertEqual(again[key], first[key], key)

    def test_markdown_and_figure(self):
        with open(os.path.join(self.out, "campaign.md")) as f:
            text = f.read()
        self.assertIn(f"| upright | {self.c['upright']} of {DRAWS} |", text)
        self.assertIn("## Failures", text)
        self.assertGreater(os.path.getsize(os.path.join(self.out, "campaign_failures.png")), 5000)


class CampaignArgumentsTest(unittest.TestCase):
    def refused(self, args):
        with tempfile.TemporaryDirectory() as out:
            done = subprocess.run([SWEEP, "velocity", "--out", out, "--build", tool_paths.BUILD_DIR] + args,
                                  capture_output=True, text=True, timeout=60)
        self.assertEqual(done.returncode, 2, done.stderr)
        return done.stderr

    def test_refused(self):
        self.assertIn("1 to 10000", self.refused(["--randomize", "0"]))
        self.assertIn("--mu", self.refused(["--randomize", "3", "--mu", "0.5"]))
        self.assertIn("--seed", self.refused(["--randomize", "3", "--seed", "-1"]))


if __name__ == "__main__":
    unittest.main()
