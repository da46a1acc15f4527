"""tools/identify on logs made here: a log from the simplified model itself with known, non-default parameters and
sensor-like noise (the fit must recover them and predict the held-out part better than the defaults), and inputs
that are not usable logs (a clear message, exit 2, no YAML)."""

import os
import re
import subprocess
import tempfile
import unittest

import tool_paths
import synthetic_board_log
from csb_tools import lcm_log
from csb.board_sensors_t import board_sensors_t

IDENTIFY = os.path.join(tool_paths.BUILD_DIR, "tools", "identify")
SIM = os.path.join(tool_paths.BUILD_DIR, "tools", "snakeboard_sim", "snakeboard_sim")
TRUE = {"m": 8.0, "l": 0.16, "J": 0.03, "Jr": 0.11, "Jw": 0.003}   # defaults: 6, 0.2, 0.016, 0.072, 0.0013
VELOCITY_NOISE = 0.005  # m/s per axis


def read_fit(path):
    """The snakeboard section and the fit's numbers of identify's YAML, by regular expression (no PyYAML in the
    Debian base): good enough for the flat keys and flow maps identify writes."""
    text = open(path).read()
    section = text.split("snakeboard:\n", 1)[1].split("fit:\n", 1)[0]
    params = {k: float(v) for k, v in re.findall(r"^\s+(\w+): (\S+)$", section, re.M)}
    std = dict((k, float(v)) for k, v in re.findall(r"(\w+): ([-\d.e]+)", re.search(r"relative_std: \{(.*)\}", text)[1]))
    errors = {}
    for name in ("held_out_before", "held_out_after"):
        body = re.search(name + r": \{(.*)\}", text)[1]
        errors[name] = {k: float(v) for k, v in re.findall(r"(\w+): ([-\d.e]+)", body)}
    return params, std, errors


@unittest.skipUnless(os.access(IDENTIFY, os.X_OK) and os.access(SIM, os.X_OK), "identify or snakeboard_sim not built")
class IdentifyRecoversParametersTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        columns = synthetic_board_log.simulate(os.path.join(cls.dir.name, "truth.csv"), TRUE, 40.0, 0.002)
        cls.log = os.path.join(cls.dir.name, "synthetic.lcmlog")
        synthetic_board_log.write_log(cls.log, columns, position_noise=0.001, angle_noise=0.002,
                                      velocity_noise=VELOCITY_NOISE, rate_noise=0.01)
        cls.yaml = os.path.join(cls.dir.name, "fit.yaml")
        cls.result = subprocess.run([IDENTIFY, cls.log, "--out", cls.yaml, "--mass", str(TRUE["m"])],
                                 capture_output=True, text=True, timeout=120)
        cls.params, cls.std, cls.errors = read_fit(cls.yaml) if cls.result.returncode == 0 else ({}, {}, {})

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_fit_succeeds_with_progress(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertIn("iteration", self.result.stderr)
        self.assertEqual(self.params["m"], TRUE["m"])

    def test_axle_distance_and_rotor_inertia_within_a_few_percent(self):
        # The kinematics fix l; the rotor's forcing (Jr psi'') dominates the yaw dynamics.
        self.assertAlmostEqual(self.params["l"] / TRUE["l"], 1.0, delta=0.01)
        self.assertAlmostEqual(self.params["Jr"] / TRUE["Jr"], 1.0, delta=0.03)

    def test_board_and_pad_inertias_within_their_stated_uncertainty(self):
        # J and Jw move the motion by about a percent of Jr's effect: the fit states large uncertainties for them,
        # which must cover the truth (2.5 sigma in log space, the relative std) and stay below 60 %.
        import math
        for key in ("J", "Jw"):
            self.assertLess(self.std[key], 0.6, key)
            self.assertLess(abs(math.log(self.params[key] / TRUE[key])), 2.5 * self.std[key], key)

    def test_held_out_prediction_better_than_defaults_and_near_noise(self):
        before, after = self.errors["held_out_before"], self.errors["held_out_after"]
        self.assertEqual(after["failed_windows"], 0)
        self.assertLess(after["rms_heading"], 0.5 * before["rms_heading"])
        self.assertLess(after["rms_velocity"], before["rms_velocity"])
        noise_floor = VELOCITY_NOISE * 2 ** 0.5  # rms of the logged velocity's noise, two axes
        self.assertLess(after["rms_velocity"], 1.5 * noise_floor)


@unittest.skipUnless(os.access(IDENTIFY, os.X_OK) and os.access(SIM, os.X_OK), "identify or snakeboard_sim not built")
class IdentifyWithKnownLossesTest(unittest.TestCase):
    """A board with rolling resistance 0.005 (0.049 m/s^2, 0.07 m/s over a 1.5 s window): told the losses
    (--losses, a coast-down's YAML), the fit predicts the held-out part better than one that assumes none."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        columns = synthetic_board_log.simulate(os.path.join(cls.dir.name, "truth.csv"),
                                               dict(TRUE, **{"rolling-resistance": 0.005}), 40.0, 0.002)
        log = os.path.join(cls.dir.name, "lossy.lcmlog")
        synthetic_board_log.write_log(log, columns, position_noise=0.001, angle_noise=0.002,
                                      velocity_noise=VELOCITY_NOISE, rate_noise=0.01)
        losses = os.path.join(cls.dir.name, "coast.yaml")
        with open(losses, "w") as f:
            f.write("snakeboard:\n  rolling_resistance: 0.005\n  rolling_damping: 0\ncoast:\n  samples: 1\n")
        cls.fits = {}
        for name, extra in (("told", ["--losses", losses]), ("lossless", [])):
            yaml = os.path.join(cls.dir.name, name + ".yaml")
            result = subprocess.run([IDENTIFY, log, "--out", yaml, "--mass", str(TRUE["m"]), "--quiet", *extra],
                                    capture_output=True, text=True, timeout=120)
            cls.fits[name] = (result, read_fit(yaml) if result.returncode == 0 else None)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_told_the_losses_the_fit_recovers_the_parameters_and_predicts_better(self):
        for name, (result, _) in self.fits.items():
            self.assertEqual(result.returncode, 0, name + ": " + result.stderr)
        params, _, errors = self.fits["told"][1]
        self.assertEqual(params["rolling_resistance"], 0.005)
        self.assertAlmostEqual(params["l"] / TRUE["l"], 1.0, delta=0.01)
        self.assertAlmostEqual(params["Jr"] / TRUE["Jr"], 1.0, delta=0.03)
        _, _, lossless_errors = self.fits["lossless"][1]
        self.assertLess(errors["held_out_after"]["rms_velocity"],
                        0.8 * lossless_errors["held_out_after"]["rms_velocity"])
        self.assertLess(errors["held_out_after"]["rms_velocity"], 1.5 * VELOCITY_NOISE * 2 ** 0.5)


@unittest.skipUnless(os.access(IDENTIFY, os.X_OK), "identify not built")
class IdentifyRefusesUnusableInputTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.yaml = os.path.join(self.dir.name, "fit.yaml")

    def tearDown(self):
        self.dir.cleanup()

    def identify(self, path):
        return subprocess.run([IDENTIFY, path, "--out", self.yaml, "--quiet"], capture_output=True, text=True,
                              timeout=60)

    def assert_refused(self, path, *phrases):
        result = self.identify(path)
        self.assertEqual(result.returncode, 2, result.stderr)
        for phrase in phrases:
            self.assertIn(phrase, result.stderr)
        self.assertFalse(os.path.exists(self.yaml))

    def test_missing_file(self):
        self.assert_refused(os.path.join(self.dir.name, "nope.lcmlog"), "cannot read")

    def test_empty_log(self):
        path = os.path.join(self.dir.name, "empty.lcmlog")
        open(path, "w").close()
        self.assert_refused(path, "no lcm-logger events")

    def test_wrong_file(self):
        path = os.path.join(self.dir.name, "metrics.json")
        with open(path, "w") as f:
            f.write('{"fell": false, "speed_rms_error_last_10s": 0.05}\n' * 50)
        self.assert_refused(path, "no lcm-logger events")

    def test_log_without_board_motion_names_the_channels(self):
        path = os.path.join(self.dir.name, "sensors_only.lcmlog")
        with lcm_log.LogWriter(path) as w:
            for k in range(10):
                m = board_sensors_t()
                m.utime, m.seq = 500 * k, k
                w.write("BOARD_SENSORS", m.encode(), 1000 + 500 * k)
        self.assert_refused(path, "BOARD_STATE", "BOARD_SENSORS (10)")

    def test_output_goes_only_where_it_is_told(self):
        # No --out: refused, and nothing appears in the current folder.
        path = os.path.join(self.dir.name, "sensors_only.lcmlog")
        open(path, "w").close()
        work = os.path.join(self.dir.name, "cwd")
        os.mkdir(work)
        result = subprocess.run([IDENTIFY, path, "--quiet"], capture_output=True, text=True, timeout=60, cwd=work)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("--out", result.stderr)
        self.assertEqual(os.listdir(work), [])
        # A folder that does not exist: refused before reading the log.
        missing = os.path.join(self.dir.name, "no_such_folder", "fit.yaml")
        result = subprocess.run([IDENTIFY, path, "--out", missing, "--quiet"], capture_output=True, text=True,
                                timeout=60)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertIn("no_such_folder", result.stderr)


if __name__ == "__main__":
    unittest.main()
