"""A few lines a person reads at the end of a scenario run, from its report directory's metrics.json.

    summarize(metrics, report_dir) -> list of lines

The scenario, upright or fallen (and when), the speed held over the last 10 s against the desired speed, the
heading and path errors, the sample-to-command latency and the missed deadlines, and where the figures and the
whole metrics.json are. A figure the report gives as null (a window that never happened) reads "n/a", never 0.
"""

import json
import os

FIGURES = ("path.png", "speed.png", "heading.png", "friction.png", "latency.png")


def _number(value, fmt, unit=""):
    if value is None:
        return "n/a"
    return f"{value:{fmt}}{unit}"


def _duration(metrics):
    for key in ("duration_s", "time"):
        if isinstance(metrics.get(key), (int, float)):
            return metrics[key]
    return None


def summarize(metrics, report_dir):
    scenario = metrics.get("scenario", "?")
    duration = _duration(metrics)
    if metrics.get("fell"):
        state = f"FELL at {_number(metrics.get('fall_time_s'), '.2f', ' s')}"
        window = "before the fall"
    else:
        state = "stayed upright"
        window = "the whole run"
    lines = [f"{scenario}: {state} ({_number(duration, '.1f', ' s')} simulated; its figures cover {window})"]

    desired = metrics.get("desired_speed")
    lines.append(
        f"speed: {_number(metrics.get('mean_speed_last_10s'), '.3f', ' m/s')} held over the last 10 s "
        f"(desired {_number(desired, '.3f', ' m/s')}), rms error {_number(metrics.get('speed_rms_error_last_10s'), '.3f', ' m/s')}; "
        f"rise time {_number(metrics.get('rise_time_s'), '.2f', ' s')}")

    path = f"path error rms {_number(metrics.get('path_error_rms'), '.3f', ' m')}"
    if metrics.get("path_points"):
        path += f", cross-track rms {_number(metrics.get('path_cross_track_rms'), '.3f', ' m')}"
    lines.append(f"heading rms error {_number(metrics.get('heading_rms_error'), '.3f', ' rad')}; {path}; "
                 f"lateral drift max {_number(metrics.get('lateral_drift_max'), '.3f', ' m')}")

    latency = metrics.get("sample_to_command_latency_us")
    if isinstance(latency, dict):
        lat = (f"p50 {_number(latency.get('p50'), 'd', ' us')}, p99 {_number(latency.get('p99'), 'd', ' us')}, "
               f"max {_number(latency.get('max'), 'd', ' us')}")
    else:
        lat = "n/a"
    lines.append(f"sample-to-command latency: {lat}; missed deadlines {_number(metrics.get('missed_deadlines'), 'd')}; "
                 f"real-time factor {_number(metrics.get('realtime_factor'), '.2f')}")

    after = metrics.get("after_fall")
    if metrics.get("fell") and isinstance(after, dict):
        lines.append("after the fall: the contact figures are in metrics.json's after_fall")

    present = [name for name in FIGURES if os.path.exists(os.path.join(report_dir, name))]
    lines.append(f"figures: {', '.join(present) if present else 'none'} in {report_dir}")
    lines.append(f"all metrics: {os.path.join(report_dir, 'metrics.json')}")
    return lines


def summarize_dir(report_dir):
    with open(os.path.join(report_dir, "metrics.json")) as f:
        metrics = json.load(f)
    return summarize(metrics, report_dir)
