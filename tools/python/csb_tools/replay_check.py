"""What a replay played and what was lost: the raw messages of the source log against what the recording of the
bus heard, and, when fresh processes ran, the robot samples their motor commands answered.

    python3 -m csb_tools.replay_check SOURCE.lcmlog RECORDING.lcmlog [--processes]

Prints one summary line per check and exits 1 when anything was lost (0 otherwise, 2 for unreadable logs).
"""

import argparse
import collections
import os
import sys

from csb_tools import channels, lcm_log

# The state messages of the generated types carry the robot sample they answer; the raw robot output its own seq.
# Both are the second int64 after utime: decoded by offset so that this needs no generated module.
_FINGERPRINT = 8  # bytes of the LCM type hash before the fields


def _int64_at(data, offset):
    return int.from_bytes(data[_FINGERPRINT + offset:_FINGERPRINT + offset + 8], "big", signed=True)


def robot_sample_seq(data):
    """robot_output_t.seq (utime, then seq)."""
    return _int64_at(data, 8)


def answered_sample_seq(data):
    """motor_command_t.sample_seq (utime, then sample_seq)."""
    return _int64_at(data, 8)


def count_raw(path):
    counts = collections.Counter()
    seqs = set()
    for e in lcm_log.read_events(path):
        if e.channel in channels.RAW_INPUT_CHANNELS:
            counts[e.channel] += 1
            if e.channel == channels.ROBOT_OUTPUT:
                seqs.add(robot_sample_seq(e.data))
    return counts, seqs


def check(source, recording, processes):
    """Returns (summary lines, lost count)."""
    played, played_seqs = count_raw(source)
    heard, _ = count_raw(recording)
    lines, lost = [], 0
    for channel in channels.RAW_INPUT_CHANNELS:
        if played[channel] == 0:
            continue
        missing = max(0, played[channel] - heard[channel])
        lost += missing
        lines.append(f"replay: {channel}: played {played[channel]}, heard {heard[channel]}, lost {missing}")
    if processes and played_seqs:
        answered = {answered_sample_seq(e.data) for e in lcm_log.read_events(recording, channels.MOTOR_COMMAND)}
        unanswered = len(played_seqs - answered)
        lost += unanswered
        lines.append(f"replay: {channels.MOTOR_COMMAND}: {len(played_seqs & answered)} of {len(played_seqs)} robot "
                     f"samples answered by the fresh controller, {unanswered} lost "
                     f"({100.0 * unanswered / len(played_seqs):.1f} %)")
    return lines, lost


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source")
    parser.add_argument("recording")
    parser.add_argument("--processes", action="store_true", help="fresh processes answered the replay")
    args = parser.parse_args(argv)
    for path in (args.source, args.recording):
        if not os.path.isfile(path):
            print(f"replay: no log {path}", file=sys.stderr)
            return 2
    lines, lost = check(args.source, args.recording, args.processes)
    for line in lines:
        print(line, file=sys.stderr)
    if lost:
        print(f"replay: {lost} messages lost", file=sys.stderr)
    return 1 if lost else 0


if __name__ == "__main__":
    sys.exit(main())
