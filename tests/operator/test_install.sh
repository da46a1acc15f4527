#!/usr/bin/env bash
# cmake --install of a build into <build>/test-install, as on the robot's user PC: every binary and config is there,
# the installed tools/launch runs the installed csb_launch, whose plans (sim and robot) name only files inside the
# prefix, and the installed controller finds its URDF from the installed config. Usage: test_install.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
prefix="$build/test-install"
share="$prefix/share/cassie_snakeboard"
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > "$build/test-install.log" || fail "cmake --install (see $build/test-install.log)"

for f in bin/csb_launch bin/sim_bridge bin/hw_bridge bin/estimator bin/controller bin/operator bin/teleop \
         bin/cassie_packet share/cassie_snakeboard/tools/launch share/cassie_snakeboard/tools/lcm-spy; do
  [ -x "$prefix/$f" ] || fail "$f is not installed (or not executable)"
done
for f in hw_bridge.yaml user_pc.nft estimator.yaml controller.yaml operator.yaml sim_bridge.yaml; do
  [ -f "$share/config/$f" ] || fail "config/$f is not installed"
done
for f in scene_flat.xml cassie_reduced.urdf; do [ -f "$share/models/$f" ] || fail "models/$f is not installed"; done
if [ -f "$build/lcmtypes/csb_lcmtypes.jar" ]; then
  [ -f "$share/lcmtypes/csb_lcmtypes.jar" ] || fail "lcm-spy's Java types are not installed"
fi

# The plans of the installed launcher, started through the installed script with no build tree in sight.
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for setup in "sim" "robot --no-board"; do
  # shellcheck disable=SC2086
  plan="$(env -u CSB_BUILD_DIR "$share/tools/launch" $setup --out "$out/run" --print-plan)" ||
    fail "installed launch $setup --print-plan exited $?"
  echo "$plan"
  [ "$(echo "$plan" | wc -l)" -ge 4 ] || fail "launch $setup: a plan of fewer than 4 processes"
  # Every absolute path in the plan lies in the prefix (the run directory is the caller's).
  paths="$(echo "$plan" | tr ' =' '\n\n' | grep '^/' | grep -v -e "^$out/")" || true
  while read -r p; do
    [ -z "$p" ] && continue
    case "$p" in "$prefix"/*) [ -e "$p" ] || fail "launch $setup names $p, which is not installed" ;;
                 *) fail "launch $setup names $p, outside the install prefix" ;; esac
  done <<< "$paths"
done

# The installed controller reads the installed config, whose URDF path is relative to it.
"$prefix/bin/controller" --config "$share/config/controller.yaml" --duration 0.3 > "$out/controller.log" 2>&1 ||
  { cat "$out/controller.log"; fail "the installed controller does not start from the installed config"; }
echo "install: every file present, plans and the controller's config resolved inside $prefix"
