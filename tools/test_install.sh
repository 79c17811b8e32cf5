#!/usr/bin/env bash
# The package from its install space alone: `make install` of the built
# workspace into a folder of its own (DESTDIR: the workspace's own install
# prefix is left alone), then, with only that install's local_setup.bash
# sourced (not setup.bash: it chains to the workspaces on CMAKE_PREFIX_PATH at
# configure time, the devel space among them when the build had it sourced; no
# devel space, no source tree on any path): a simulated collection, a fit, the
# evaluator on the fitted model, and a simulated lap through roslaunch on a
# private ROS master. Each step must take its files from the install (a
# program that reached back into the source tree would pass in a checkout and
# fail for a user of the installed package), and says so.
#   bash tools/test_install.sh [OUT_DIR]     (default: a new temporary folder)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
ros_network_check || exit 1
out=${1:-$(mktemp -d "${TMPDIR:-/tmp}/prismbot_install.XXXXXX")}
mkdir -p "$out"
[[ -f $ws/build/Makefile ]] || bash "$repo/tools/build.sh"

echo "== make install (DESTDIR=$out/root)"
make -C "$ws/build" install DESTDIR="$out/root" >"$out/install.log" 2>&1 ||
  { tail -20 "$out/install.log"; exit 1; }
prefix=$(find "$out/root" -name setup.bash -path '*/install/setup.bash' -print -quit)
[[ -n $prefix ]] || { echo "no install/setup.bash under $out/root" >&2; exit 1; }
prefix=$(dirname "$prefix")

# A clean environment: only Debian's ROS and the install.
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
# Every step under strace: afterwards no file of the source tree or the devel
# space may have been opened or run (the install must be whole by itself).
step=0
run() {
  step=$((step + 1))
  env -i HOME="$out" PATH=/usr/bin:/bin TMPDIR="$out" ROS_HOME="$out/ros" \
    ROS_MASTER_URI="http://localhost:$port" ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}" \
    PRISMBOT_PLANT_CACHE="$out/solved_plants" \
    strace -f -qq -e trace=openat,execve -o "$out/trace.$step" \
    bash -c "source '$prefix/local_setup.bash' && cd '$out' && $1"
}
share=$(run 'rospack find prismbot')
[[ $share == "$prefix/share/prismbot" ]] || { echo "rospack finds prismbot at $share, not in the install" >&2; exit 1; }
for f in config/plant_default.yaml config/mdp_step.yaml data/thesis/README.md launch/sim.launch cfg/Mdp.cfg LICENSE; do
  [[ -e $share/$f ]] || { echo "not installed: share/prismbot/$f" >&2; exit 1; }
done
lib=$prefix/lib/prismbot

echo "== a simulated collection (prismbot_sim_collect from the install)"
run "'$lib/prismbot_sim_collect' --out collect.bag --repeats 6 --quiet"
echo "== the fit (fit_models from the install)"
run "'$lib/fit_models' collect.bag --out models --epochs 200" 2>&1 | tr '\r' '\n' | grep -v epoch | tail -3
grep -q "Table 5.1" "$out/models/fit_report.txt" ||
  { echo "the fit did not compare with Table 5.1 (data/thesis not found in the install)" >&2; exit 1; }
echo "== the evaluator on the fitted table (prismbot_eval from the install)"
run "'$lib/prismbot_eval' --controller mdp --model models/gaussian_table.yaml --command-period 0.5 --seeds 1 --json" >"$out/eval.json"
/usr/bin/python3 - "$out/eval.json" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))["runs"][0]
seed = run["per_seed"][0]
assert seed["completed"], seed
print("prismbot_eval from the install: a completed lap, RMS cross-track %.2f mm" % (
    1e3 * seed["rms_cross_track_m"]))
PY
echo "== a simulated lap (roslaunch prismbot sim.launch from the install, master on port $port)"
run "timeout 300 roslaunch -p $port prismbot sim.launch rviz:=false laps:=1 speedup:=8" >"$out/lap.log" 2>&1 ||
  { tail -30 "$out/lap.log"; echo "the lap from the install failed" >&2; exit 1; }
grep -E "RMS|prismbot lap" "$out/lap.log" | head -3
src_real=$(realpath "$repo")
ws_real=$(realpath "$ws")
if grep -h -E "\"($src_real|$repo|$ws_real)/" "$out"/trace.* | grep -v ENOENT | head -5 | grep . >&2; then
  echo "the install reached into the source tree or the workspace (above)" >&2
  exit 1
fi
echo "install space: collection, fit, evaluator and lap all ran from $prefix," \
  "no file of $repo opened"
