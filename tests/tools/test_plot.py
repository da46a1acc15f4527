"""tools/plot on synthetic report directories shaped like the scenario runner's."""

import os
import struct
import subprocess
import tempfile
import unittest

import tool_paths
import synthetic_report
from csb_tools import report

SINGLE_RUN = ["path.png", "speed.png", "heading.png", "friction.png", "pads.png", "pelvis.png", "gait.png",
              "torques.png"]
MIN_PNG_BYTES = 15_000   # a blank matplotlib figure of this size is under 10 kB


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        raise AssertionError(f"{path} is not a PNG")
    return struct.unpack(">II", head[16:24])


class PlotTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def plot(self, *args):
        return subprocess.run([tool_paths.tool("plot"), *args], capture_output=True, text=True, timeout=120)

    def assert_figure(self, path):
        self.assertTrue(os.path.isfile(path), path)
        width, height = png_size(path)
        self.assertGreaterEqual(width, 600, path)
        self.assertGreaterEqual(height, 350, path)
        self.assertGreater(os.path.getsize(path), MIN_PNG_BYTES, path)

    def test_full_run_and_lean_comparison_write_every_figure_into_the_report(self):
        lean = synthetic_report.write_report(os.path.join(self.dir.name, "lean"))
        no_lean = synthetic_report.write_report(os.path.join(self.dir.name, "nolean"), lean=False)
        done = self.plot(lean, no_lean)
        self.assertEqual(done.returncode, 0, done.stderr)
        for name in SINGLE_RUN + ["friction_lean_vs_nolean.png"]:
            self.assert_figure(os.path.join(lean, name))
        self.assertFalse(os.path.exists(os.path.join(no_lean, "path.png")))

    def test_fallen_run_with_absent_windows_plots_and_marks_the_fall(self):
        import json
        from csb_tools import figures
        run = synthetic_report.write_report(os.path.join(self.dir.name, "fell"), duration_s=8)
        path = os.path.join(run, "metrics.json")
        with open(path) as f:
            metrics = json.load(f)
        metrics.update({"fell": True, "fall_time_s": 5.0, "speed_rms_error_last_10s": None,
                        "heading_rms_error": None, "after_fall": {"slip_events": 3}})
        with open(path, "w") as f:
            json.dump(metrics, f)
        fallen = report.Report(run)
        self.assertEqual(figures.fall_time(fallen), 5.0)
        for draw in (figures.speed_figure, figures.heading_figure, figures.friction_figure):
            self.assert_figure(draw(fallen, run))
        metrics["fell"] = False
        with open(path, "w") as f:
            json.dump(metrics, f)
        self.assertIsNone(figures.fall_time(report.Report(run)))

    def test_out_directory_receives_the_figures(self):
        run = synthetic_report.write_report(os.path.join(self.dir.name, "run"), duration_s=3)
        out = os.path.join(self.dir.name, "figures")
        self.assertEqual(self.plot(run, "--out", out).returncode, 0)
        self.assertEqual(sorted(os.listdir(out)), sorted(SINGLE_RUN))

    def test_two_sample_stand_run_still_plots(self):
        run = synthetic_report.write_report(os.path.join(self.dir.name, "stand"), duration_s=0.02, scenario="stand")
        done = self.plot(run)
        self.assertEqual(done.returncode, 0, done.stderr)
        for name in SINGLE_RUN:
            self.assertTrue(os.path.isfile(os.path.join(run, name)), name)

    def test_header_only_run_succeeds_without_figures(self):
        run = synthetic_report.write_report(os.path.join(self.dir.name, "empty"), duration_s=0)
        done = self.plot(run)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("no samples", done.stdout)
        self.assertFalse([f for f in os.listdir(run) if f.endswith(".png")])

    def test_report_without_metrics_or_optional_columns_plots_what_it_has(self):
        run = os.path.join(self.dir.name, "bare")
        os.makedirs(run)
        with open(os.path.join(run, "timeseries.csv"), "w") as f:
            f.write("t,x,y,speed\n" + "".join(f"{0.1 * k},{0.0},{0.05 * k},{0.5}\n" for k in range(50)))
        done = self.plot(run)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(sorted(f for f in os.listdir(run) if f.endswith(".png")), ["path.png", "speed.png"])

    def test_missing_timeseries_fails(self):
        done = self.plot(self.dir.name)
        self.assertEqual(done.returncode, 2)
        self.assertIn("no timeseries.csv", done.stderr)

    def test_obstacles_come_from_the_metrics_else_from_the_scene(self):
        run = synthetic_report.write_report(os.path.join(self.dir.name, "obst"), duration_s=0.1)
        self.assertEqual(report.Report(run).obstacles(), synthetic_report.OBSTACLES)  # models/scene_obstacles.xml
        with open(os.path.join(run, "metrics.json"), "w") as f:
            f.write('{"scenario": "obstacles", "obstacles": [{"x": 1, "y": 2, "radius": 0.5}]}')
        self.assertEqual(report.Report(run).obstacles(), [(1.0, 2.0, 0.5)])


if __name__ == "__main__":
    unittest.main()
