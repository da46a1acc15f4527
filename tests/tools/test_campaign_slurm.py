"""tools/sweep --randomize --slurm on the single-node Slurm of test_sweep_slurm: a 2-draw campaign of 1.5 s stand
runs through an array job and the gathering job, and its campaign.json matches a local run of the same campaign
(every figure but the wall-clock real-time factor: lockstep runs are deterministic)."""

import json
import os
import subprocess
import tempfile
import unittest

import slurm_single_node
import tool_paths

SWEEP = tool_paths.tool("sweep")
ARGS = ["stand", "--randomize", "2", "--seed", "5", "--duration", "1.5", "--build", tool_paths.BUILD_DIR]


def comparable(path):
    with open(path) as f:
        c = json.load(f)
    c["metrics"].pop("realtime_factor")
    for failure in c["failures"]:
        failure.pop("variation_file")  # the run's directory under each campaign's own DIR
    return c


class CampaignThroughSlurmTest(unittest.TestCase):
    def test_campaign_json_matches_a_local_run(self):
        missing = slurm_single_node.missing_programs()
        if missing:
            raise AssertionError(f"Slurm is not installed ({', '.join(missing)} missing): run tools/setup")
        with tempfile.TemporaryDirectory() as tmp:
            slurm = slurm_single_node.SingleNodeSlurm(os.path.join(tmp, "slurm"))
            through = os.path.join(tmp, "through_slurm")
            try:
                slurm.start()
                done = subprocess.run([SWEEP] + ARGS + ["--out", through, "--slurm", "--slurm-wait"],
                                      capture_output=True, text=True, timeout=300, env=slurm.env)
            finally:
                slurm.stop()
            self.assertEqual(done.returncode, 0, done.stderr + slurm.logs())
            self.assertIn("submitted to Slurm: array job", done.stderr)
            self.assertIn("# Campaign of stand: 2 randomized runs", done.stdout)
            local = os.path.join(tmp, "local")
            here = subprocess.run([SWEEP] + ARGS + ["--out", local, "--jobs", "2"], capture_output=True, text=True,
                                  timeout=300)
            self.assertEqual(here.returncode, 0, here.stderr)
            a = comparable(os.path.join(through, "campaign.json"))
            b = comparable(os.path.join(local, "campaign.json"))
            self.assertEqual(a["runs"], 2)
            self.assertEqual(a["upright"], 2)
            self.assertEqual(a, b)


if __name__ == "__main__":
    unittest.main()
