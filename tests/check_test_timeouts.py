#!/usr/bin/env python3
"""Fails when a registered ctest case has no TIMEOUT (a hang would then hold the whole suite).

Usage: check_test_timeouts.py CTEST BUILD_DIR
Reads `ctest --show-only=json-v1` in BUILD_DIR and prints every case without a TIMEOUT property.
"""
import json
import subprocess
import sys


def main() -> int:
    ctest, build_dir = sys.argv[1], sys.argv[2]
    out = subprocess.run([ctest, "--show-only=json-v1"], cwd=build_dir, check=True, capture_output=True,
                         text=True).stdout
    tests = json.loads(out)["tests"]
    missing = []
    for test in tests:
        props = {p["name"]: p["value"] for p in test.get("properties", [])}
        timeout = props.get("TIMEOUT")
        if timeout is None or float(timeout) <= 0:
            missing.append(test["name"])
    for name in missing:
        print(f"no TIMEOUT: {name}")
    print(f"{len(tests) - len(missing)} of {len(tests)} cases have a TIMEOUT")
    return 1 if missing or not tests else 0


if __name__ == "__main__":
    sys.exit(main())
