"""The scenarios' bounds (tools/scenario/bounds.yaml): which a run's metrics.json keeps and which it breaks. The
system tests read the same table (tests/system/scenario_bounds.h)."""

import os

import yaml

BOUNDS_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenario", "bounds.yaml")


class BoundsError(ValueError):
    """A bounds table that cannot be used: the message names the file, the scenario and the key."""


def load(path=BOUNDS_FILE):
    try:
        with open(path) as f:
            table = yaml.safe_load(f)
    except OSError as e:
        raise BoundsError(f"{path}: cannot read the file ({e.strerror})")
    except yaml.YAMLError as e:
        raise BoundsError(f"{path}: not valid YAML: {e}")
    if not isinstance(table, dict):
        raise BoundsError(f"{path}: must be a map of scenario names to bounds")
    for scenario, bounds in table.items():
        if not isinstance(bounds, dict):
            raise BoundsError(f"{path}: {scenario}: must be a map of metric keys to bounds")
        for key, bound in bounds.items():
            if not isinstance(bound, dict) or not bound or set(bound) - {"max", "min", "equals", "max_key"}:
                raise BoundsError(f"{path}: {scenario}.{key}: a bound is a map of max, min, equals or max_key")
    return table


def lookup(metrics, dotted):
    """The value at a dotted path (list items by index), None when absent or null."""
    value = metrics
    for part in dotted.split("."):
        if isinstance(value, list):
            try:
                value = value[int(part)]
            except (ValueError, IndexError):
                return None
        elif isinstance(value, dict):
            value = value.get(part)
        else:
            return None
        if value is None:
            return None
    return value


def _why_null(metrics, key, bound):
    """Why a bounded figure is null. A speed step's settle time is null when the speed was not inside its band at
    the run's end: said with the time the run left after the step, which may be shorter than the bound itself
    (then the run could not show the bound kept, and the draw counts as out of it)."""
    parts = key.split(".")
    if len(parts) == 3 and parts[0] == "speed_steps" and parts[2] == "settle_time_s":
        start = lookup(metrics, f"speed_steps.{parts[1]}.start_s")
        end = lookup(metrics, f"speed_steps.{parts[1]}.end_s")
        if start is not None and end is not None:
            left = end - start
            if "max" in bound and left < bound["max"]:
                return f"not settled in the {left:.3g} s the run left after the step, shorter than the bound"
            return f"not settled in the {left:.3g} s the run left after the step"
    if key == "rise_time_s":
        return "the speed never reached 90 % of the asked speed"
    return "not measured, or never inside its band"


def violations(metrics, bounds):
    """The bounds `metrics` breaks, each as 'key value (bound)'; empty when it keeps all of them."""
    broken = []
    for key, bound in bounds.items():
        value = lookup(metrics, key)
        if value is None:
            broken.append(f"{key} null ({_why_null(metrics, key, bound)})")
            continue
        if "equals" in bound and value != bound["equals"]:
            broken.append(f"{key} {value} (must be {bound['equals']})")
        if "max" in bound and not value <= bound["max"]:
            broken.append(f"{key} {value:.4g} (max {bound['max']})")
        if "min" in bound and not value >= bound["min"]:
            broken.append(f"{key} {value:.4g} (min {bound['min']})")
        if "max_key" in bound:
            limit = lookup(metrics, bound["max_key"])
            if limit is None or not value < limit:
                broken.append(f"{key} {value:.4g} (below {bound['max_key']} {limit})")
    return broken
