#!/usr/bin/env bash
# The main job, no hardware needed, results in output/ (or $OUT):
#  1. the simulated Prism bot follows the figure-8 under the tuned differential
#     drive: the batch evaluation over 10 seeds, and the plant's difficulty (one
#     line per effect switched off);
#  2. a system-identification run on the simulated robot (the default schedule,
#     recorded to a bag) and the Gaussian table and network fitted to it, with
#     the report beside thesis Table 5.1 and the plots;
#  3. one lap through the real nodelets and topics on sim time.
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

out=${OUT:-$repo/output}
mkdir -p "$out"
echo "results go to $out"
echo
echo "== batch evaluation: differential drive, default plant, 10 seeds, a new command at every pose"
prismbot_eval=$ws/devel/lib/prismbot/prismbot_eval
"$prismbot_eval" --seeds 10 --ablation
echo
echo "== the thesis' regime: one command per 0.5 s model step"
"$prismbot_eval" --seeds 10 --command-period 0.5 --params "$repo/config/diff_drive_step.yaml" | tail -n 2
echo
echo "== system identification on the simulated robot: default schedule, default plant"
"$ws/devel/lib/prismbot/prismbot_sim_collect" --out "$out/collect.bag" --seed 1
echo
echo "== fitting the Gaussian table and the network"
python3 "$repo/scripts/fit_models" "$out/collect.bag" --out "$out/models"
echo
echo "== one lap through the nodelets (sim + controller on /clock, rviz=${RVIZ:-false})"
roslaunch prismbot sim.launch rviz:="${RVIZ:-false}" laps:=1 2>&1 | grep --line-buffered -E '^prismbot run:|\[(ERROR|FATAL)\]' || true
