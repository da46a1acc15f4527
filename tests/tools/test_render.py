"""render (build/tools/render): a 1 s run of the velocity scenario rolling from 0.5 m/s, rendered offscreen under
Xvfb into an MP4 whose frame count, size and content ffprobe and ffmpeg check; a log without ground truth fails
clearly."""

import os
import shutil
import subprocess
import tempfile
import unittest

import tool_paths
from csb_tools import lcm_log
from csb.board_sensors_t import board_sensors_t
from csb.ground_truth_t import ground_truth_t

RENDER = os.path.join(tool_paths.BUILD_DIR, "tools", "render")
SCENARIO = os.path.join(tool_paths.BUILD_DIR, "tools", "scenario")
WIDTH, HEIGHT, FPS = 320, 240, 30
HAVE_TOOLS = all(shutil.which(p) for p in ("xvfb-run", "ffmpeg", "ffprobe"))


def headless_env():
    env = dict(os.environ)
    env.pop("DISPLAY", None)   # render must start its own Xvfb
    return env


def truth_duration(log):
    times = [ground_truth_t.decode(e.data).utime for e in lcm_log.read_events(log, "SIM_GROUND_TRUTH")]
    return (times[-1] - times[0]) * 1e-6


def frame(video, index):
    """Frame `index` of the video as raw RGB bytes."""
    return subprocess.run(["ffmpeg", "-loglevel", "error", "-i", video, "-vf", f"select=eq(n\\,{index})",
                           "-vframes", "1", "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                          capture_output=True, check=True, timeout=60).stdout


@unittest.skipUnless(HAVE_TOOLS, "xvfb-run, ffmpeg or ffprobe missing")
@unittest.skipUnless(os.access(RENDER, os.X_OK) and os.access(SCENARIO, os.X_OK), "render or scenario not built")
class RenderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        report = os.path.join(cls.dir.name, "report")
        subprocess.run([SCENARIO, "velocity", "--initial-speed", "0.5", "--duration", "1", "--no-plots", "--quiet",
                        "--out", report], check=True, capture_output=True, timeout=120)
        cls.log = os.path.join(report, "run.lcmlog")
        cls.video = os.path.join(cls.dir.name, "run.mp4")
        cls.result = subprocess.run([RENDER, cls.log, "--out", cls.video, "--width", str(WIDTH), "--height",
                                     str(HEIGHT), "--fps", str(FPS)],
                                    capture_output=True, text=True, timeout=120, env=headless_env())

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_video_has_a_frame_per_step_of_the_run_at_the_size_asked(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertIn("render: frame", self.result.stderr)
        probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                "stream=nb_read_frames,width,height", "-of", "csv=p=0", self.video],
                               capture_output=True, text=True, check=True, timeout=60).stdout.strip()
        width, height, frames = (int(v) for v in probe.split(","))
        self.assertEqual((width, height), (WIDTH, HEIGHT))
        expected = int(truth_duration(self.log) * FPS + 1e-6) + 1   # t = 0, 1/fps, ... up to the last sample
        self.assertEqual(frames, expected)
        self.assertIn(f"{expected} frames", self.result.stdout)
        self.assertIn("scene_flat.xml", self.result.stdout, "the scene the run's report records")

    def test_frames_show_a_scene_that_moves(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        first, last = frame(self.video, 0), frame(self.video, FPS - 1)
        self.assertEqual(len(first), WIDTH * HEIGHT * 3)
        self.assertEqual(len(last), WIDTH * HEIGHT * 3)
        mean = sum(first) / len(first)
        spread = (sum((b - mean) ** 2 for b in first[::7]) / len(first[::7])) ** 0.5
        self.assertGreater(spread, 10.0, "a drawn scene, not a blank frame")
        changed = sum(abs(a - b) > 16 for a, b in zip(first[::3], last[::3])) / (WIDTH * HEIGHT)
        self.assertGreater(changed, 0.02, "the board rolled 0.5 m: the floor and the robot moved in the picture")


@unittest.skipUnless(HAVE_TOOLS, "xvfb-run, ffmpeg or ffprobe missing")
@unittest.skipUnless(os.access(RENDER, os.X_OK), "render not built")
class RenderRefusesTest(unittest.TestCase):
    def test_log_without_ground_truth(self):
        with tempfile.TemporaryDirectory() as d:
            log, video = os.path.join(d, "field.lcmlog"), os.path.join(d, "run.mp4")
            with lcm_log.LogWriter(log) as w:
                for k in range(5):
                    m = board_sensors_t()
                    m.utime, m.seq = 500 * k, k
                    w.write("BOARD_SENSORS", m.encode(), 1000 + k)
            scene = os.path.join(tool_paths.SOURCE_DIR, "models", "scene_flat.xml")
            result = subprocess.run([RENDER, log, "--out", video, "--scene", scene], capture_output=True, text=True,
                                    timeout=60, env=headless_env())
            self.assertEqual(result.returncode, 2)
            self.assertIn("no SIM_GROUND_TRUTH", result.stderr)
            self.assertFalse(os.path.exists(video))

    def test_the_scene_comes_from_the_runs_report(self):
        with tempfile.TemporaryDirectory() as d:
            log, video = os.path.join(d, "run.lcmlog"), os.path.join(d, "run.mp4")
            open(log, "wb").close()
            # No report beside the log and no --scene: refused, never a guessed scene.
            result = subprocess.run([RENDER, log, "--out", video], capture_output=True, text=True, timeout=60,
                                    env=headless_env())
            self.assertEqual(result.returncode, 2)
            self.assertIn("--scene", result.stderr)
            # The report names the scene the run used: that one is loaded (here it is gone, and render says so).
            with open(os.path.join(d, "metrics.json"), "w") as f:
                f.write('{"scenario": "obstacles", "scene_file": "/nonexistent/scene_obstacles.xml"}\n')
            result = subprocess.run([RENDER, log, "--out", video], capture_output=True, text=True, timeout=60,
                                    env=headless_env())
            self.assertEqual(result.returncode, 2)
            self.assertIn("/nonexistent/scene_obstacles.xml", result.stderr)
            self.assertFalse(os.path.exists(video))


if __name__ == "__main__":
    unittest.main()
