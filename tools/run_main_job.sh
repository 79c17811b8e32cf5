#!/usr/bin/env bash
# The main job, no hardware needed: the simulated Prism bot follows the figure-8
# under the tuned differential-drive baseline. Prints the batch evaluation over
# 10 seeds (and the plant's difficulty, one line per effect switched off), then
# runs one lap through the real nodelets and topics on sim time.
#   RVIZ=true bash tools/run_main_job.sh   to watch the live lap in rviz.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${PRISMBOT_WS:-$repo/.ws}
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

bash "$repo/tools/build.sh" >/dev/null
# shellcheck disable=SC1091
set +u  # catkin\'s setup scripts read unset variables
source "$ws/devel/setup.bash"
set -u

echo "== batch evaluation: differential drive, default plant, 10 seeds, a new command at every pose"
prismbot_eval=$ws/devel/lib/prismbot/prismbot_eval
"$prismbot_eval" --seeds 10 --ablation
echo
echo "== the thesis' regime: one command per 0.5 s model step"
"$prismbot_eval" --seeds 10 --command-period 0.5 --params "$repo/config/diff_drive_step.yaml" | tail -n 2
echo
echo "== one lap through the nodelets (sim + controller on /clock, rviz=${RVIZ:-false})"
roslaunch prismbot sim.launch rviz:="${RVIZ:-false}" laps:=1 2>&1 | grep --line-buffered -E '^prismbot run:|\[(ERROR|FATAL)\]' || true
