"""A campaign's failures that were the drive gait's thrust limit: report directories of made-up velocity runs (the
runner's timeseries.csv header, its controller.yaml key), one where the speed loop asked for the gait's full
amplitude while the board stayed short of 0.5 m/s, and others where it did not; campaign.json and campaign.md must
name only the first as thrust-limited."""

import json
import os
import tempfile
import unittest

import tool_paths  # noqa: F401  (puts the tools' package on the path)
from csb_tools import campaign, thrust_limit
from synthetic_report import HEADER

DT = 0.01


def write_run(root, name, speed_of_t, command_of_t, asked=0.5, duration_s=20.0, rolling_resistance=0.008,
              amplitude_max=0.2, mean_speed=0.40):
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, "timeseries.csv"), "w") as f:
        f.write(",".join(HEADER) + "\n")
        for k in range(int(round(duration_s / DT))):
            t = k * DT
            values = dict.fromkeys(HEADER, 0.0)
            values.update(t=t, speed=speed_of_t(t), speed_d=asked, gait_amplitude=command_of_t(t))
            f.write(",".join(f"{values[h]:.6g}" for h in HEADER) + "\n")
    with open(os.path.join(d, "controller.yaml"), "w") as f:
        f.write(f"ride:\n  frequency: 8.0\n  amplitude_max: {amplitude_max}   # rad\n")
    metrics = {"scenario": "velocity", "fell": False, "qp_failures": 0, "rise_time_s": None,
               "speed_window_start_s": 10.0, "speed_rms_error_last_10s": 0.5 - mean_speed,
               "mean_speed_last_10s": mean_speed, "lateral_drift_max": 0.05,
               "variation": {"seed": 7, "rolling_resistance": rolling_resistance}}
    with open(os.path.join(d, "metrics.json"), "w") as f:
        json.dump(metrics, f)
    with open(os.path.join(d, "exit_code"), "w") as f:
        f.write("0\n")
    return {"id": name, "scenario": "velocity", "randomize": 7, "seed": 7, "dir": d}


def rising_to(top):
    return lambda t: min(top, 0.05 * t)


def slewed(a_max):
    return lambda t: min(a_max, 0.2 * t)   # the planner's slew: 0.2 rad/s


class ThrustLimitTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = cls.tmp.name
        cls.runs = [
            # Full amplitude from 1 s on, the board levels off at 0.40 m/s: thrust-limited.
            write_run(root, "limited", rising_to(0.40), slewed(0.2)),
            # Short of the speed as long, but the loop asked for half the gait: the loop, not the thrust.
            write_run(root, "loop_asked_less", rising_to(0.40), slewed(0.1)),
            # Full amplitude, but short of the speed only during its first 0.8 s (out of bounds on its rise time).
            write_run(root, "briefly_short", lambda t: 0.3 if t < 0.8 else 0.5, lambda t: 0.2, mean_speed=0.5),
            # Never short of the speed: no share to give.
            write_run(root, "never_short", lambda t: 0.5, lambda t: 0.2, mean_speed=0.5),
            # Backwards at -0.5 m/s: the full negative amplitude while the board levels at -0.40.
            write_run(root, "limited_backwards", lambda t: -rising_to(0.40)(t), lambda t: -slewed(0.2)(t),
                      asked=-0.5, mean_speed=-0.40),
        ]
        cls.c = campaign.summarise(cls.runs, root, "/nonexistent/build", [])
        cls.by_id = {f["id"]: f for f in cls.c["failures"]}
        campaign.write_markdown(os.path.join(root, "campaign.md"), cls.c)
        with open(os.path.join(root, "campaign.md")) as f:
            cls.markdown = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_a_run_at_full_thrust_short_of_its_speed_is_thrust_limited(self):
        limit = self.by_id["limited"]["thrust_limit"]
        self.assertTrue(limit["limited"])
        # Below 0.45 m/s for the whole run: 20 s; the command at full amplitude from 0.98 s on: 95 %.
        self.assertAlmostEqual(limit["seconds_short"], 20.0, delta=0.02)
        self.assertAlmostEqual(limit["share_at_full_thrust"], 0.951, delta=0.002)
        self.assertIn("thrust at its limit: the gait at full amplitude for 95 % of the 20.0 s",
                      self.by_id["limited"]["reason"])
        self.assertIn("rolling resistance 0.008", self.by_id["limited"]["reason"])

    def test_a_loop_that_asked_for_less_is_not(self):
        limit = self.by_id["loop_asked_less"]["thrust_limit"]
        self.assertFalse(limit["limited"])
        self.assertEqual(limit["share_at_full_thrust"], 0.0)
        self.assertNotIn("thrust at its limit", self.by_id["loop_asked_less"]["reason"])

    def test_a_run_short_of_its_speed_for_under_a_second_is_not(self):
        limit = self.by_id["briefly_short"]["thrust_limit"]
        self.assertFalse(limit["limited"])
        self.assertAlmostEqual(limit["seconds_short"], 0.8, delta=0.02)
        self.assertEqual(limit["share_at_full_thrust"], 1.0)
        never = self.by_id["never_short"]["thrust_limit"]
        self.assertFalse(never["limited"])
        self.assertIsNone(never["share_at_full_thrust"])   # never short: no share to give, not 0

    def test_backwards_counts_the_signed_command(self):
        self.assertTrue(self.by_id["limited_backwards"]["thrust_limit"]["limited"])

    def test_the_campaign_counts_and_the_report_says_so(self):
        self.assertEqual(self.c["thrust_limited_failures"], 2)
        self.assertIn("2 of the 5 failures rode upright with the drive gait at its full thrust", self.markdown)

    def test_missing_series_or_config_gives_no_figure(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertIsNone(thrust_limit.measure(d))
            with open(os.path.join(d, "controller.yaml"), "w") as f:
                f.write("ride:\n  amplitude_max: 0.2\n")
            self.assertIsNone(thrust_limit.measure(d))
            with open(os.path.join(d, "timeseries.csv"), "w") as f:
                f.write("t,speed\n0,0.1\n")
            self.assertIsNone(thrust_limit.measure(d))


if __name__ == "__main__":
    unittest.main()
