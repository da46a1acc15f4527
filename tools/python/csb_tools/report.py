"""A scenario report directory: timeseries.csv as numpy columns, metrics.json, and the obstacles of the run."""

import csv
import json
import math
import os
import xml.etree.ElementTree as ElementTree

import numpy as np

from .lcm_types import REPO_ROOT


class Report:
    def __init__(self, directory):
        self.directory = directory
        self.columns = read_timeseries(os.path.join(directory, "timeseries.csv"))
        self.metrics = read_metrics(os.path.join(directory, "metrics.json"))
        self.name = os.path.basename(os.path.normpath(directory))

    @property
    def rows(self):
        return len(self.columns.get("t", ()))

    def has(self, *names):
        return all(n in self.columns for n in names)

    def mu(self):
        return self.metrics.get("friction_coefficient")

    def planned_path(self):
        """(x, y) arrays of the path ridden (path.csv, written by the runner for a spec with a path), or None."""
        path = os.path.join(self.directory, "path.csv")
        if not os.path.isfile(path):
            return None
        columns = read_timeseries(path)
        if "x" not in columns or len(columns["x"]) < 2:
            return None
        return columns["x"], columns["y"]

    def obstacles(self):
        """(x, y, radius) of each obstacle: metrics.json "obstacles" if the runner wrote them, else the spheres
        named obstacle* in the scenario's MJCF scene (models/scene_<scenario>.xml)."""
        listed = self.metrics.get("obstacles")
        if listed:
            return [_obstacle(o) for o in listed]
        scenario = self.metrics.get("scenario")
        if not scenario:
            return []
        return scene_obstacles(os.path.join(REPO_ROOT, "models", f"scene_{scenario}.xml"))


def read_timeseries(path):
    """Column name -> float array. A missing or header-only file gives empty columns; unparsable cells are NaN."""
    if not os.path.isfile(path):
        return {}
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            return {}
        rows = [r for r in reader if len(r) == len(header)]
    data = np.full((len(rows), len(header)), np.nan)
    for i, row in enumerate(rows):
        for j, cell in enumerate(row):
            try:
                data[i, j] = float(cell)
            except ValueError:
                pass
    return {name.strip(): data[:, j] for j, name in enumerate(header)}


def read_metrics(path):
    if not os.path.isfile(path):
        return {}
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def scene_obstacles(scene_path):
    if not os.path.isfile(scene_path):
        return []
    found = []
    for geom in ElementTree.parse(scene_path).iter("geom"):
        if not geom.get("name", "").startswith("obstacle"):
            continue
        pos = [float(v) for v in geom.get("pos", "0 0 0").split()]
        size = [float(v) for v in geom.get("size", "0").split()]
        found.append((pos[0], pos[1], size[0]))
    return found


def _obstacle(o):
    if isinstance(o, dict):
        return (float(o["x"]), float(o["y"]), float(o.get("radius", o.get("r", 0.0))))
    return (float(o[0]), float(o[1]), float(o[2]) if len(o) > 2 else 0.0)


def unwrap(angles):
    """Continuous angle trace (NaN-tolerant), so a heading through +-pi does not jump."""
    out = np.array(angles, dtype=float)
    good = np.isfinite(out)
    if good.any():
        out[good] = np.unwrap(out[good])
    return out


def wrap_to_pi(a):
    return (a + math.pi) % (2 * math.pi) - math.pi
