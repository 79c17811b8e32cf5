#!/usr/bin/env bash
# Runs every test of prismbot: gtest, rostest and pytest. Installs what it needs
# and builds first. Exits non-zero when any test fails (catkin_make run_tests
# alone exits 0 on failures; catkin_test_results is the verdict).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${PRISMBOT_WS:-$repo/.ws}
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

bash "$repo/tools/build.sh"
cd "$ws"
# shellcheck disable=SC1091
set +u  # catkin\'s setup scripts read unset variables
source devel/setup.bash
set -u
results=$ws/build/test_results
rm -rf "$results"
mkdir -p "$results/prismbot"

# rviz needs a display: give the tests a virtual one unless there is a real one.
# A free display number: another X server (or a stale lock) may hold :87.
if [[ -z ${DISPLAY:-} ]]; then
  display=87
  while [[ -e /tmp/.X$display-lock || -e /tmp/.X11-unix/X$display ]]; do display=$((display + 1)); done
  Xvfb ":$display" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb_pid=$!
  trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
  export DISPLAY=":$display"
fi
export LIBGL_ALWAYS_SOFTWARE=1

status=0
catkin_make run_tests -j1 || status=$?
python3 -m pytest -q "$repo/test/pytest" --junit-xml="$results/prismbot/pytest-prismbot.xml" || true
# The NatNet and VRPN parsers under libFuzzer with ASan and UBSan, a fixed number of runs.
bash "$repo/tools/fuzz_parsers.sh" --runs "${PRISMBOT_FUZZ_RUNS:-300000}" \
  --junit "$results/prismbot/fuzz-prismbot.xml" || status=1

echo
echo "== test results"
catkin_test_results --all "$results" | grep -v -E '^Skipping' || true
catkin_test_results "$results" >/dev/null || status=1
# The closing line, "N passed, N failed", counted per test case.
python3 "$repo/tools/junit_summary.py" "$results" || status=1
exit $status
