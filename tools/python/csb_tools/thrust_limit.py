"""Whether a run fell short of its asked speed with the drive gait at its full thrust: the speed loop asking for all
of ride.amplitude_max while the board stayed below the speed. Then the shortfall is the gait's thrust limit against
the run's losses (docs/controller.md, "Limits on the lossy board": the rotor's acceleration and the pad swing that
the feet's grip on the pads allows), not the speed loop; a campaign's report says so for each such failure."""

import os

import numpy as np
import yaml

from .report import read_timeseries

SHORT_OF = 0.9        # short of the speed: below 90 % of the asked speed, in the asked direction
FULL = 0.98           # at full thrust: the signed command at 98 % of ride.amplitude_max or beyond
LIMITED_SHARE = 0.8   # thrust-limited: at full thrust for 80 % of the time short of the speed
MIN_SHORT_S = 1.0     # and short of it for at least 1 s
MIN_ASKED = 0.05      # m/s; a stop or a stand asks for no thrust


def amplitude_max(run_dir):
    """ride.amplitude_max of the controller config the run used (its report's controller.yaml), or None."""
    try:
        with open(os.path.join(run_dir, "controller.yaml")) as f:
            value = (yaml.safe_load(f) or {}).get("ride", {}).get("amplitude_max")
    except (OSError, yaml.YAMLError, AttributeError):
        return None
    return float(value) if isinstance(value, (int, float)) and value > 0 else None


def measure(run_dir):
    """{"seconds_short", "share_at_full_thrust", "limited"} of the run's time series, or None when the run has no
    readable time series or config. share_at_full_thrust is None when the board was never short of its speed."""
    a_max = amplitude_max(run_dir)
    if a_max is None:
        return None
    columns = read_timeseries(os.path.join(run_dir, "timeseries.csv"))
    names = ("t", "speed", "speed_d", "gait_amplitude")
    if not all(n in columns for n in names):
        return None
    t, speed, asked, command = (columns[n] for n in names)
    if np.isnan(np.stack([t, speed, asked, command])).any():
        return None
    steps = np.diff(t)
    dt = steps[steps > 0][0] if (steps > 0).any() else 0.0
    sign = np.where(asked > 0, 1.0, -1.0)
    short = (np.abs(asked) >= MIN_ASKED) & (sign * speed < SHORT_OF * np.abs(asked))
    full = short & (sign * command >= FULL * a_max)
    n_short = int(short.sum())
    seconds_short = n_short * float(dt)
    share = int(full.sum()) / n_short if n_short else None   # plain floats: campaign.json is written by json
    return {"seconds_short": round(seconds_short, 3),
            "share_at_full_thrust": None if share is None else round(share, 4),
            "limited": share is not None and seconds_short >= MIN_SHORT_S and share >= LIMITED_SHARE}


def describe(limit, rolling_resistance):
    """The sentence a failure's reason carries when it was thrust-limited."""
    loss = f", rolling resistance {rolling_resistance:.4g}" if isinstance(rolling_resistance, (int, float)) else ""
    return (f"thrust at its limit: the gait at full amplitude for {100 * limit['share_at_full_thrust']:.0f} % of the "
            f"{limit['seconds_short']:.1f} s below {100 * SHORT_OF:.0f} % of the asked speed{loss}")
