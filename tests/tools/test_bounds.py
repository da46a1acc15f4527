"""csb_tools.bounds: the shipped table loads, a run inside its bounds keeps all of them and each broken, null or
missing figure is named; a table that cannot be used is refused with the file and the key."""

import os
import tempfile
import unittest

import tool_paths  # noqa: F401  (sets the paths)
from csb_tools import bounds


class BoundsTest(unittest.TestCase):
    def test_shipped_table_has_the_campaign_and_loop_scenarios(self):
        table = bounds.load()
        for name in ("velocity", "circle", "stop", "off_reference", "off_speed", "shove_on_path", "yaw_push",
                     "low_friction_patch", "sinusoid_short"):
            self.assertIn(name, table)
        self.assertEqual(table["circle"]["heading_rms_error"], {"max": 0.08})

    def test_violations_name_each_broken_figure(self):
        table = bounds.load()
        stop = {"fell": False, "qp_failures": 0,
                "speed_steps": [{"desired": 0.5, "settle_time_s": 3.0}, {"desired": 0.0, "settle_time_s": 6.5}]}
        self.assertEqual(bounds.violations(stop, table["stop"]), [])
        stop["speed_steps"][1]["settle_time_s"] = 8.5
        self.assertEqual(bounds.violations(stop, table["stop"]), ["speed_steps.1.settle_time_s 8.5 (max 8.0)"])
        stop["speed_steps"][1]["settle_time_s"] = None
        self.assertIn("null", bounds.violations(stop, table["stop"])[0])
        # A step the run left less time after than the bound: said so, and still out of bounds.
        stop["speed_steps"][1].update(start_s=15.0, end_s=20.0)
        self.assertEqual(bounds.violations(stop, table["stop"]),
                         ["speed_steps.1.settle_time_s null (not settled in the 5 s the run left after the step, "
                          "shorter than the bound)"])
        stop["speed_steps"][1].update(end_s=30.0)
        self.assertEqual(bounds.violations(stop, table["stop"]),
                         ["speed_steps.1.settle_time_s null (not settled in the 15 s the run left after the step)"])
        stop["fell"] = True
        self.assertIn("fell True (must be False)", bounds.violations(stop, table["stop"]))
        velocity = {"fell": False, "qp_failures": 0, "rise_time_s": 21.0, "speed_window_start_s": 20.0,
                    "speed_rms_error_last_10s": 0.015, "mean_speed_last_10s": 0.485, "lateral_drift_max": 0.1}
        self.assertEqual(bounds.violations(velocity, table["velocity"]),
                         ["rise_time_s 21 (below speed_window_start_s 20.0)"])
        velocity["rise_time_s"] = None
        self.assertEqual(bounds.violations(velocity, table["velocity"]),
                         ["rise_time_s null (the speed never reached 90 % of the asked speed)"])

    def test_unusable_tables_are_refused(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaisesRegex(bounds.BoundsError, "cannot read"):
                bounds.load(os.path.join(d, "none.yaml"))
            bad = os.path.join(d, "bad.yaml")
            with open(bad, "w") as f:
                f.write("stop:\n  fell: {below: 3}\n")
            with self.assertRaisesRegex(bounds.BoundsError, "stop.fell"):
                bounds.load(bad)
            with open(bad, "w") as f:
                f.write("stop: [1, 2\n")
            with self.assertRaisesRegex(bounds.BoundsError, "not valid YAML"):
                bounds.load(bad)


if __name__ == "__main__":
    unittest.main()
