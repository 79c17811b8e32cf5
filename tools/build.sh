#!/usr/bin/env bash
# Makes the catkin workspace (.ws beside the sources, or $PRISMBOT_WS) and builds
# prismbot in it. Installs the Debian packages first unless PRISMBOT_SKIP_DEPS=1.
# Shows how far the build is; the whole output goes to $ws/build.log, whose
# last lines are printed if the build fails.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${PRISMBOT_WS:-$repo/.ws}
# ROS Python and catkin live in Debian's interpreter, not a pyenv one on PATH.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

[[ ${PRISMBOT_SKIP_DEPS:-0} == 1 ]] || bash "$repo/tools/install_deps.sh"

mkdir -p "$ws/src"
[[ -L $ws/src/prismbot ]] || ln -sfn "$repo" "$ws/src/prismbot"
touch "$ws/CATKIN_IGNORE"  # the workspace lives in the sources; linters must not walk it
cd "$ws"
log=$ws/build.log
echo "build: catkin_make in $ws (full output: $log)"
status=0
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
  -DCATKIN_ENABLE_TESTING=ON -j"$(nproc)" "$@" >"$log" 2>&1 &
build=$!
# Progress: make's percentage, one line per tenth (a log stays short, a terminal sees it move).
shown=-10
while kill -0 "$build" 2>/dev/null; do
  pct=$(grep -oE '^\[ *[0-9]+%\]' "$log" 2>/dev/null | tail -n 1 | tr -dc '0-9' || true)
  if [[ -n $pct ]] && ((pct >= shown + 10)); then
    echo "build: ${pct}%"
    shown=$pct
  fi
  sleep 1
done
wait "$build" || status=$?
if ((status != 0)); then
  echo "build: FAILED (exit $status); the last lines of $log:" >&2
  tail -n 40 "$log" >&2
  exit "$status"
fi
echo "build: done"
