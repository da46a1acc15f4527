"""The feedback loops exercised: runs started off their reference and disturbed mid-run pass their bounds with the
shipped gains (system.loops.<case>), and the controller with each loop's gains zeroed fails at least one of them
(system.loops.MutationCheck, which names the case that caught each)."""

import os
import shutil
import sys
import unittest

import yaml

import loop_runs
import tool_paths  # noqa: F401  (sets the paths)

# Each loop, the gains that cut it (controller/config/controller.yaml) and the cases tried on it in turn, cheapest
# and likeliest first; the first that fails catches it.
# Measured: off_reference catches the speed (never inside 0.05 m/s), heading (0.78 m off the line at the end),
# lateral (0.35 m off) and balance-rate cuts (26 slips, the line never regained); the 4 s sinusoid the lean cut
# (3 slips).
MUTANTS = [
    ("speed", {"ride.kv": 0.0, "ride.ki_speed": 0.0}, ["off_reference", "off_speed"]),
    ("heading", {"ride.k_heading": 0.0, "ride.d_heading": 0.0}, ["off_reference", "yaw_push"]),
    ("lateral", {"ride.k_lateral": 0.0, "ride.d_lateral": 0.0}, ["off_reference", "shove_on_path"]),
    ("lean", {"ride.lean_max": 0.0}, ["sinusoid_short"]),
    ("balance rate", {"balance.dr": [0.0, 0.0, 0.0]}, ["off_reference", "yaw_push"]),
]


def mutated_config(changes, out_path):
    """The shipped controller config with `changes` (dotted keys), its URDF path made absolute."""
    with open(loop_runs.CONTROLLER_CONFIG) as f:
        cfg = yaml.safe_load(f)
    for dotted, value in changes.items():
        section, key = dotted.split(".")
        assert key in cfg[section], f"controller.yaml has no {dotted}"
        cfg[section][key] = value
    cfg["urdf_path"] = os.path.normpath(os.path.join(os.path.dirname(loop_runs.CONTROLLER_CONFIG), cfg["urdf_path"]))
    with open(out_path, "w") as f:
        yaml.safe_dump(cfg, f)
    return out_path


class LoopCase(unittest.TestCase):
    case = None

    def test_within_bounds_with_the_shipped_gains(self):
        out = loop_runs.temp_dir(f"loops_{self.case}_")
        try:
            rc, metrics, broken, said = loop_runs.run_case(self.case, os.path.join(out, "run"))
            self.assertEqual(rc, 0, said)
            self.assertEqual(broken, [], f"{self.case}: {broken}")
        finally:
            shutil.rmtree(out, ignore_errors=True)


class OffReference(LoopCase):
    case = "off_reference"


class OffSpeed(LoopCase):
    case = "off_speed"


class ShoveOnPath(LoopCase):
    case = "shove_on_path"


class YawPush(LoopCase):
    case = "yaw_push"


class LowFrictionPatch(LoopCase):
    case = "low_friction_patch"


class MutationCheck(unittest.TestCase):
    def test_every_loop_cut_fails_a_case(self):
        out = loop_runs.temp_dir("mutants_")
        survivors = []
        try:
            for loop, changes, cases in MUTANTS:
                config = mutated_config(changes, os.path.join(out, f"{loop.replace(' ', '_')}.yaml"))
                caught = None
                for case in cases:
                    rc, _, broken, _ = loop_runs.run_case(case, os.path.join(out, f"{loop}_{case}"), config)
                    if broken:
                        caught = (case, broken)
                        break
                gains = ", ".join(f"{k} {v}" for k, v in changes.items())
                if caught:
                    print(f"mutation check: {loop} loop cut ({gains}): caught by {caught[0]}: "
                          f"{'; '.join(caught[1])}", file=sys.stderr, flush=True)
                else:
                    print(f"mutation check: {loop} loop cut ({gains}): SURVIVED {', '.join(cases)}",
                          file=sys.stderr, flush=True)
                    survivors.append(loop)
        finally:
            shutil.rmtree(out, ignore_errors=True)
        self.assertEqual(survivors, [], "loops whose cut no case caught")


if __name__ == "__main__":
    unittest.main()
