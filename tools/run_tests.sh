#!/usr/bin/env bash
# Runs every test of prismbot: gtest, rostest and pytest. Installs what it needs
# and builds first. Exits non-zero when any test fails (catkin_make run_tests
# alone exits 0 on failures; catkin_test_results is the verdict).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${PRISMBOT_WS:-$repo/.ws}
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

"$repo/tools/build.sh"
cd "$ws"
# shellcheck disable=SC1091
set +u  # catkin\'s setup scripts read unset variables
source devel/setup.bash
set -u
results=$ws/build/test_results
rm -rf "$results"
mkdir -p "$results/prismbot"

# rviz needs a display: give the tests a virtual one unless there is a real one.
if [[ -z ${DISPLAY:-} ]]; then
  Xvfb :87 -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb_pid=$!
  trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
  export DISPLAY=:87
fi
export LIBGL_ALWAYS_SOFTWARE=1

status=0
catkin_make run_tests -j1 || status=$?
python3 -m pytest -q "$repo/test/pytest" --junit-xml="$results/prismbot/pytest-prismbot.xml" || true

echo
echo "== test results"
catkin_test_results --all "$results" | grep -v -E '^Skipping' || true
summary=$(catkin_test_results "$results" | tail -n 1) || status=1
echo "$summary"
# One plain closing line: "N passed, N failed".
if [[ $summary =~ ([0-9]+)\ tests,\ ([0-9]+)\ errors,\ ([0-9]+)\ failures,\ ([0-9]+)\ skipped ]]; then
  tests=${BASH_REMATCH[1]} errors=${BASH_REMATCH[2]} failures=${BASH_REMATCH[3]} skipped=${BASH_REMATCH[4]}
  failed=$((errors + failures))
  echo "prismbot: $((tests - failed - skipped)) passed, $failed failed, $skipped skipped"
  ((failed == 0)) || status=1
else
  echo "prismbot: could not read the test summary"
  status=1
fi
exit $status
