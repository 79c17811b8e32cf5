#!/usr/bin/env bash
# Runs every test of prismbot: gtest, rostest and pytest. Installs what it needs
# and builds first. Exits non-zero when any test fails (catkin_make run_tests
# alone exits 0 on failures; catkin_test_results is the verdict).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
ros_network_check || exit 1

bash "$repo/tools/build.sh"
cd "$ws"
source_workspace
# Every run its own temporary folder (the tests' files, logs and fixtures),
# removed at the end: no run reads another's leftovers.
run_tmp=$(mktemp -d "${TMPDIR:-/tmp}/prismbot_tests.XXXXXX")
export TMPDIR=$run_tmp TEST_TMPDIR=$run_tmp
# ROS's own files (logs, the radio's TOC cache) in the run's folder, not ~/.ros.
export ROS_HOME=$run_tmp/ros_home
# The loopback ports the mocap and hardware tests serve on: a block of 100
# free ones for this run (PRISMBOT_TEST_PORT_BASE + 0..99), so that two runs
# on one machine never meet on a port.
PRISMBOT_TEST_PORT_BASE=$(/usr/bin/python3 - <<'PY'
import random, socket
def free(port):
    for kind in (socket.SOCK_STREAM, socket.SOCK_DGRAM):
        s = socket.socket(socket.AF_INET, kind)
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
        finally:
            s.close()
    return True
for base in random.sample(range(20000, 60000, 100), 400):
    if all(free(base + k) for k in range(100)):
        print(base)
        break
PY
)
export PRISMBOT_TEST_PORT_BASE
echo "tests: loopback ports $PRISMBOT_TEST_PORT_BASE-$((PRISMBOT_TEST_PORT_BASE + 99))"
# Solved plants are kept for this run only: every test run solves its plants afresh.
export PRISMBOT_PLANT_CACHE=$run_tmp/solved_plants
cleanup() {
  [[ -n ${xvfb_pid:-} ]] && kill "$xvfb_pid" 2>/dev/null
  rm -rf "$run_tmp"
}
trap cleanup EXIT
results=$ws/build/test_results
rm -rf "$results"
mkdir -p "$results/prismbot"

# rviz needs a display: give the tests a virtual one unless there is a real one.
if [[ -z ${DISPLAY:-} ]]; then
  start_virtual_display  # its Xvfb is killed by cleanup
fi
export LIBGL_ALWAYS_SOFTWARE=1

status=0
catkin_make run_tests -j1 || status=$?
(cd "$run_tmp" && python3 -m pytest -q -p no:cacheprovider "$repo/test/pytest" \
  --junit-xml="$results/prismbot/pytest-prismbot.xml") || true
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
