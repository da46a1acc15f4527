"""tools/replay: only the raw channels go on the bus, at the requested speed, and a fresh estimator and controller
answer the replayed samples (never the recorded outputs). Run in a private network namespace."""

import collections
import os
import subprocess
import tempfile
import unittest

import tool_paths
from csb_tools import channels, lcm_log
from csb.board_sensors_t import board_sensors_t
from csb.board_state_t import board_state_t
from csb.controller_debug_t import controller_debug_t
from csb.ground_truth_t import ground_truth_t
from csb.motor_command_t import motor_command_t
from csb.operator_command_t import operator_command_t
from csb.process_status_t import process_status_t
from csb.robot_output_t import robot_output_t
from csb.robot_state_t import robot_state_t

RATE_HZ = 200
STALE_SEQ = 10**9   # sample_seq of the recorded estimator's and controller's outputs: must never come back


def robot_output(k):
    m = robot_output_t()
    m.utime, m.seq = k * 1_000_000 // RATE_HZ, k
    m.imu_data_good, m.is_calibrated, m.radio_signal_good = True, True, True
    m.imu_orientation = [1.0, 0.0, 0.0, 0.0]
    m.imu_linear_acceleration = [0.0, 0.0, 9.81]
    m.radio_channel = [0.0] * 8 + [1.0] + [0.0] * 7
    return m


def write_field_log(path, samples):
    """A log as the full stack records it: raw inputs and the outputs of the estimator and the controller."""
    with lcm_log.LogWriter(path) as w:
        for k in range(samples):
            utime = k * 1_000_000 // RATE_HZ
            board = board_sensors_t()
            board.utime, board.seq = utime, k
            truth = ground_truth_t()
            truth.utime, truth.sample_seq = utime, k
            state, board_state, command = robot_state_t(), board_state_t(), motor_command_t()
            for stale in (state, board_state, command):
                stale.utime, stale.sample_seq = utime, STALE_SEQ + k
            status = process_status_t()
            status.process = "controller"
            recorded = [(channels.ROBOT_OUTPUT, robot_output(k)), (channels.BOARD_SENSORS, board),
                        (channels.GROUND_TRUTH, truth), (channels.ROBOT_STATE, state),
                        (channels.BOARD_STATE, board_state), (channels.MOTOR_COMMAND, command),
                        (channels.CONTROLLER_DEBUG, controller_debug_t()), ("STATUS_controller", status),
                        (channels.ROBOT_OUTPUT + "_COPY", robot_output(k))]
            if k % 50 == 0:
                recorded.append((channels.OPERATOR_COMMAND, operator_command_t()))
            for channel, message in recorded:
                w.write(channel, message.encode(), utime)


class ReplayTestBase(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.log = os.path.join(self.dir.name, "field.lcmlog")
        self.record = os.path.join(self.dir.name, "rerun.lcmlog")

    def tearDown(self):
        self.dir.cleanup()

    def replay(self, *args, build=tool_paths.BUILD_DIR):
        return subprocess.run([tool_paths.tool("replay"), self.log, "--build", build, "--lcm-url", tool_paths.LCM_URL,
                               *args], capture_output=True, text=True, timeout=60)

    def recorded(self):
        events = collections.defaultdict(list)
        for e in lcm_log.read_events(self.record):
            events[e.channel].append(e)
        return events


class ReplayFilterTest(ReplayTestBase):
    def test_only_raw_channels_are_played_unchanged(self):
        samples = 100
        write_field_log(self.log, samples)
        done = self.replay("--no-processes", "--record", self.record, "--speed", "2")
        self.assertEqual(done.returncode, 0, done.stderr)
        events = self.recorded()
        self.assertEqual(set(events), set(channels.RAW_INPUT_CHANNELS))
        self.assertEqual(len(events[channels.OPERATOR_COMMAND]), samples // 50)
        for channel in (channels.ROBOT_OUTPUT, channels.BOARD_SENSORS, channels.GROUND_TRUTH):
            self.assertGreaterEqual(len(events[channel]), 0.98 * samples, channel)
        played = [robot_output_t.decode(e.data) for e in events[channels.ROBOT_OUTPUT]]
        self.assertEqual([m.seq for m in played], sorted(m.seq for m in played))
        self.assertEqual(events[channels.ROBOT_OUTPUT][0].data, robot_output(played[0].seq).encode())

    def test_speed_scales_the_playback_time(self):
        write_field_log(self.log, 2 * RATE_HZ)  # 2 s of data
        self.assertEqual(self.replay("--no-processes", "--record", self.record, "--speed", "4").returncode, 0)
        received = [e.utime for e in self.recorded()[channels.ROBOT_OUTPUT]]
        self.assertNotEqual(received, [])
        self.assertAlmostEqual((received[-1] - received[0]) * 1e-6, 2.0 / 4, delta=0.2)

    def test_bad_arguments_fail_before_anything_starts(self):
        write_field_log(self.log, 1)
        for args, message in [(("--speed", "0"), "--speed"), (("--frobnicate",), "unknown option")]:
            done = self.replay(*args)
            self.assertEqual(done.returncode, 2, args)
            self.assertIn(message, done.stderr)
        done = self.replay(build=self.dir.name)
        self.assertEqual(done.returncode, 2)
        self.assertIn("estimator", done.stderr)
        os.remove(self.log)
        self.assertIn("no such log", self.replay("--no-processes").stderr)


class ReplayProcessesTest(ReplayTestBase):
    def setUp(self):
        super().setUp()
        for name in ("estimator", "controller"):
            if not os.access(os.path.join(tool_paths.BUILD_DIR, name, name), os.X_OK):
                self.skipTest(f"no {name} binary in {tool_paths.BUILD_DIR}")

    def test_fresh_estimator_and_controller_answer_the_replayed_samples(self):
        samples = RATE_HZ  # one second
        write_field_log(self.log, samples)
        done = self.replay("--record", self.record)
        self.assertEqual(done.returncode, 0, done.stderr)
        events = self.recorded()
        played = {robot_output_t.decode(e.data).seq for e in events[channels.ROBOT_OUTPUT]}
        self.assertGreaterEqual(len(played), 0.98 * samples)
        for channel, message_type in ((channels.ROBOT_STATE, robot_state_t), (channels.BOARD_STATE, board_state_t),
                                      (channels.MOTOR_COMMAND, motor_command_t)):
            messages = [message_type.decode(e.data) for e in events[channel]]
            # The controller's damping once the replay's samples stop answers no sample (seq -1).
            unanswering = [m for m in messages if m.sample_seq == -1]
            if channel == channels.MOTOR_COMMAND:
                self.assertTrue(all(m.mode == motor_command_t.MODE_DAMPING for m in unanswering))
            else:
                self.assertEqual(unanswering, [], channel)
            answered = [m.sample_seq for m in messages if m.sample_seq != -1]
            self.assertGreaterEqual(len(answered), 0.9 * len(played), channel)
            self.assertTrue(set(answered) <= played, f"{channel} answers samples that were not replayed")
        self.assertIn("STATUS_estimator", events)
        self.assertIn("STATUS_controller", events)
        # It says what it played and that nothing was lost.
        self.assertIn(f"CASSIE_OUTPUT: played {samples}, heard {samples}, lost 0", done.stderr)
        self.assertIn(f"{samples} of {samples} robot samples answered by the fresh controller, 0 lost", done.stderr)

    def test_faster_than_the_robot_is_refused_with_the_reason(self):
        write_field_log(self.log, 10)
        done = self.replay("--speed", "2")
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn("above x1 the bus loses samples", done.stderr)


class ReplayLossCountTest(ReplayTestBase):
    """replay_check, the count behind replay's last lines, on a recording that lost messages."""

    def test_lost_inputs_and_unanswered_samples_are_counted_and_fail(self):
        from csb_tools import replay_check
        write_field_log(self.log, 100)
        with lcm_log.LogWriter(self.record) as w:
            for k in range(100):
                if k % 10 == 3:
                    continue  # the bus lost every tenth robot sample: nobody answered it
                w.write(channels.ROBOT_OUTPUT, robot_output(k).encode(), k)
                if k % 25 != 0:  # and the controller skipped four more
                    command = motor_command_t()
                    command.sample_seq = k
                    w.write(channels.MOTOR_COMMAND, command.encode(), k)
        lines, lost = replay_check.check(self.log, self.record, processes=True)
        text = "\n".join(lines)
        self.assertIn("CASSIE_OUTPUT: played 100, heard 90, lost 10", text)
        self.assertIn("BOARD_SENSORS: played 100, heard 0, lost 100", text)
        self.assertIn("86 of 100 robot samples answered by the fresh controller, 14 lost (14.0 %)", text)
        self.assertEqual(lost, 10 + 100 + 100 + 2 + 14)
        self.assertEqual(replay_check.main([self.log, self.record, "--processes"]), 1)
        self.assertEqual(replay_check.main([self.log, self.log]), 0)  # a recording that heard everything


if __name__ == "__main__":
    unittest.main()
