"""tools/identify --coast: the board's rolling losses from a coast-down. A log written here from the closed form of a
coast with known losses and noise (fast), inputs that are not coast-downs (exit 2, no YAML), and two real coasts
of the full simulation at two rolling resistances (CoastOfTheSimulationTest: the scenario runner, a private network
namespace)."""

import math
import os
import re
import subprocess
import tempfile
import unittest

import numpy as np

import tool_paths
from csb_tools import lcm_log
from csb.ground_truth_t import ground_truth_t

IDENTIFY = os.path.join(tool_paths.BUILD_DIR, "tools", "identify")
SCENARIO = os.path.join(tool_paths.BUILD_DIR, "tools", "scenario")
G = 9.81


def write_coast_log(path, crr, damping, heading=1.5708, u0=1.0, duration=12.0, noise=0.005, seed=3):
    """SIM_GROUND_TRUTH at 500 Hz of a board coasting along its heading: u = (u0 + c/b) exp(-b t) - c/b, c = g Crr,
    with white noise on the rates and positions that follow the exact motion."""
    rng = np.random.default_rng(seed)
    c, b = G * crr, damping
    with lcm_log.LogWriter(path) as w:
        for k in range(int(duration / 0.002) + 1):
            t = 0.002 * k
            u = max((u0 + c / b) * math.exp(-b * t) - c / b, 0.0)
            s = ((u0 + c / b) * (1 - math.exp(-b * t)) - c * t) / b
            m = ground_truth_t()
            m.utime = int(round(t * 1e6))
            m.step = m.sample_seq = k
            m.board_planar = [s * math.cos(heading), s * math.sin(heading), heading, 0.0, 0.0, 0.0]
            m.board_planar_rate = [u * math.cos(heading) + rng.normal(0, noise),
                                   u * math.sin(heading) + rng.normal(0, noise), rng.normal(0, 0.01), 0.0, 0.0, 0.0]
            m.nq = m.nv = 0
            m.qpos, m.qvel = [], []
            w.write("SIM_GROUND_TRUTH", m.encode(), 1_000_000 + m.utime)


def read_coast_yaml(path):
    """The two losses of the snakeboard section and the flat keys of the coast section, by regular expression."""
    text = open(path).read()
    section = text.split("snakeboard:\n", 1)[1].split("coast:\n", 1)[0]
    params = {k: float(v) for k, v in re.findall(r"^\s+(\w+): ([-\d.e]+)", section, re.M)}
    coast = {k: v for k, v in re.findall(r"^  (\w+): (.*?)(?:\s+#.*)?$", text.split("coast:\n", 1)[1], re.M)}
    return params, coast


def identify_coast(log, yaml, *extra):
    return subprocess.run([IDENTIFY, "--coast", log, "--out", yaml, "--quiet", *extra], capture_output=True,
                          text=True, timeout=60)


@unittest.skipUnless(os.access(IDENTIFY, os.X_OK), "identify not built")
class CoastOfASyntheticLogTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.yaml = os.path.join(self.dir.name, "coast.yaml")

    def tearDown(self):
        self.dir.cleanup()

    def test_losses_recovered_and_written_for_the_controller(self):
        log = os.path.join(self.dir.name, "coast.lcmlog")
        write_coast_log(log, crr=0.007, damping=0.004)
        result = identify_coast(log, self.yaml)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("rolling resistance 0.007", result.stdout)
        params, coast = read_coast_yaml(self.yaml)
        self.assertEqual(set(params), {"rolling_resistance", "rolling_damping"})
        self.assertAlmostEqual(params["rolling_resistance"] / 0.007, 1.0, delta=0.02)
        self.assertAlmostEqual(params["rolling_damping"], 0.004, delta=0.002)
        self.assertEqual(coast["channel"], "SIM_GROUND_TRUTH")
        self.assertEqual(coast["direction"], "forward")
        self.assertEqual(coast["pivot_friction"], "not identified")
        start, end = (float(v) for v in coast["fit_interval_s"].strip("[]").split(","))
        self.assertAlmostEqual(start, 1.0, delta=0.01)
        self.assertGreater(end, 10.0)

    def test_known_slope_is_taken_out(self):
        # The same coast taken as 0.002 rad uphill: g sin(0.002) of the deceleration is the slope's.
        log = os.path.join(self.dir.name, "coast.lcmlog")
        write_coast_log(log, crr=0.007, damping=0.004, noise=0.0)
        result = identify_coast(log, self.yaml, "--slope", "0.002")
        self.assertEqual(result.returncode, 0, result.stderr)
        params, _ = read_coast_yaml(self.yaml)
        self.assertAlmostEqual(params["rolling_resistance"], 0.005, delta=1e-4)

    def test_an_earlier_fit_is_carried_with_the_losses(self):
        log = os.path.join(self.dir.name, "coast.lcmlog")
        write_coast_log(log, crr=0.007, damping=0.004)
        base = os.path.join(self.dir.name, "ride_fit.yaml")
        with open(base, "w") as f:
            f.write("snakeboard:\n  l: 0.112\n  Jr: 0.0726\nfit:\n  iterations: 4\n")
        result = identify_coast(log, self.yaml, "--base", base)
        self.assertEqual(result.returncode, 0, result.stderr)
        params, _ = read_coast_yaml(self.yaml)
        self.assertEqual(params["l"], 0.112)
        self.assertEqual(params["Jr"], 0.0726)
        self.assertEqual(params["m"], 6.0)
        self.assertAlmostEqual(params["rolling_resistance"] / 0.007, 1.0, delta=0.02)
        with open(base, "w") as f:
            f.write("snakeboard:\n  wheels: 4\n")
        refused = identify_coast(log, os.path.join(self.dir.name, "other.yaml"), "--base", base)
        self.assertEqual(refused.returncode, 2)
        self.assertIn("snakeboard.wheels: unknown key", refused.stderr)

    def test_not_a_coast_down_is_refused(self):
        log = os.path.join(self.dir.name, "still.lcmlog")
        write_coast_log(log, crr=0.005, damping=0.002, u0=0.04)
        result = identify_coast(log, self.yaml)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("not a coast-down", result.stderr)
        self.assertIn("--skip", result.stderr)
        self.assertFalse(os.path.exists(self.yaml))

    def test_bad_invocations_are_refused(self):
        log = os.path.join(self.dir.name, "coast.lcmlog")
        write_coast_log(log, crr=0.005, damping=0.002, duration=3.0)
        both = subprocess.run([IDENTIFY, log, "--coast", log, "--out", self.yaml], capture_output=True, text=True,
                              timeout=60)
        self.assertEqual(both.returncode, 2)
        self.assertIn("one of the two", both.stderr)
        missing = identify_coast(os.path.join(self.dir.name, "nope.lcmlog"), self.yaml)
        self.assertEqual(missing.returncode, 2)
        self.assertIn("cannot read", missing.stderr)
        steep = identify_coast(log, self.yaml, "--slope", "0.5")
        self.assertEqual(steep.returncode, 2)
        self.assertIn("--slope", steep.stderr)
        self.assertFalse(os.path.exists(self.yaml))


@unittest.skipUnless(os.access(IDENTIFY, os.X_OK) and os.access(SCENARIO, os.X_OK), "identify or scenario not built")
class CoastOfTheSimulationTest(unittest.TestCase):
    """The built-in coast scenario, 9 s from 1 m/s, at the scene's Crr 0.005 and at 0.01: the fit finds the simulated
    rolling resistance within 10 % (measured: see docs/bringup.md)."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.fits = {}
        for crr in (0.005, 0.01):
            out = os.path.join(cls.dir.name, "coast_%g" % crr)
            run = subprocess.run([SCENARIO, "coast", "--duration", "9", "--rolling-resistance", str(crr), "--out", out,
                                  "--no-plots", "--quiet"], capture_output=True, text=True, timeout=120)
            yaml = os.path.join(cls.dir.name, "fit_%g.yaml" % crr)
            fit = identify_coast(os.path.join(out, "run.lcmlog"), yaml) if run.returncode == 0 else None
            cls.fits[crr] = (run, fit, read_coast_yaml(yaml) if fit is not None and fit.returncode == 0 else None)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_rolling_resistance_within_ten_percent_at_both_settings(self):
        for crr, (run, fit, parsed) in self.fits.items():
            with self.subTest(crr=crr):
                self.assertEqual(run.returncode, 0, run.stderr)
                self.assertEqual(fit.returncode, 0, fit.stderr)
                params, coast = parsed
                self.assertAlmostEqual(params["rolling_resistance"] / crr, 1.0, delta=0.1, msg=fit.stdout)
                # The wheel bearings' damping (2e-5 N m s/rad on each of four 35 mm wheels, about 35 kg): 0.002 1/s.
                self.assertLess(abs(params["rolling_damping"]), 0.01, fit.stdout)
                self.assertLess(abs(float(coast["heading_change"])), 0.1, "the coast ran straight")


if __name__ == "__main__":
    unittest.main()
