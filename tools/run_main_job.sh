#!/usr/bin/env bash
# The main job, no hardware needed, results in output/ (or $OUT):
#  1. the simulated Prism bot follows the figure-8 under the tuned differential
#     drive: the batch evaluation over 10 seeds, and the plant's difficulty (one
#     line per effect switched off);
#  2. a system-identification run on the simulated robot (the default schedule,
#     recorded to a bag) and the Gaussian table and network fitted to it, with
#     the report beside thesis Table 5.1 and the plots;
#  3. the figure-8 with the differential drive, the MDP on the Gaussian table
#     and the MDP on the network: 10 seeds each in the thesis' regime (one
#     command per 0.5 s step), in the layout of the thesis' Table 5.2 with its
#     numbers beside ours (table_5_2.md);
#  4. one lap of each through the real nodelets and topics on sim time,
#     recorded (runs/*.bag) and evaluated from the bags with their plots
#     (plots/: trajectories over the path, errors over time).
#   RVIZ=true bash tools/run_main_job.sh   to watch the live lap in rviz.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
ros_network_check || exit 1

bash "$repo/tools/build.sh"
source_workspace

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
echo "== the figure-8, 10 seeds, one command per 0.5 s model step (the thesis' regime)"
mkdir -p "$out/eval"
"$prismbot_eval" --seeds 10 --command-period 0.5 --json >"$out/eval/diff_drive.json"
"$prismbot_eval" --seeds 10 --command-period 0.5 --controller mdp \
  --model "$out/models/gaussian_table.yaml" --json >"$out/eval/mdp_gaussian.json"
"$prismbot_eval" --seeds 10 --command-period 0.5 --controller mdp \
  --model "$out/models/mlp.yaml" --json >"$out/eval/mdp_network.json"
echo "== the same on the plant family (config/plant_family.yaml, 8 members, 5 seeds each): mean and worst member"
family=(--plant-family "$repo/config/plant_family.yaml" --members 8 --seeds 5 --command-period 0.5 --json)
"$prismbot_eval" "${family[@]}" >"$out/eval/family_diff_drive.json"
"$prismbot_eval" "${family[@]}" --controller mdp --model "$out/models/gaussian_table.yaml" \
  >"$out/eval/family_mdp_gaussian.json"
"$prismbot_eval" "${family[@]}" --controller mdp --model "$out/models/mlp.yaml" \
  >"$out/eval/family_mdp_network.json"
python3 "$repo/scripts/thesis_table" --thesis "$repo/data/thesis/README.md" \
  --diff-drive "$out/eval/diff_drive.json" --mdp-gaussian "$out/eval/mdp_gaussian.json" \
  --mdp-network "$out/eval/mdp_network.json" \
  --family "$out/eval/family_diff_drive.json" "$out/eval/family_mdp_gaussian.json" \
  "$out/eval/family_mdp_network.json" | tee "$out/table_5_2.md"
echo
echo "== one lap of each through the nodelets (sim + controller on /clock, recorded; rviz=${RVIZ:-false})"
mkdir -p "$out/runs"
lap() {  # label, then sim.launch args
  local label=$1
  shift
  local bag=$out/runs/$label.bag log=$out/runs/$label.log
  echo "-- $label (roslaunch output: $log)"
  rm -f "$bag"
  roslaunch prismbot sim.launch rviz:="${RVIZ:-false}" laps:=1 command_period:=0.5 record:=true \
    bag:="$bag" "$@" >"$log" 2>&1 || true
  grep -E '^prismbot (run|planner):|\[(ERROR|FATAL)\]' "$log" || true
  if [[ ! -s $bag ]]; then
    echo "main job: the $label lap wrote no bag; roslaunch said:" >&2
    tail -n 25 "$log" >&2
    exit 1
  fi
}
lap diff_drive controller:=diff_drive params_file:="$repo/config/diff_drive_step.yaml"
lap mdp_gaussian controller:=mdp params_file:="$repo/config/mdp_step.yaml" \
  model_file:="$out/models/gaussian_table.yaml"
lap mdp_network controller:=mdp params_file:="$repo/config/mdp_step.yaml" \
  model_file:="$out/models/mlp.yaml"
echo
echo "== evaluating the recorded runs from their bags"
python3 "$repo/scripts/evaluate_run" "$out/runs/diff_drive.bag" "$out/runs/mdp_gaussian.bag" \
  "$out/runs/mdp_network.bag" --labels diff_drive,mdp_gaussian,mdp_network --out "$out/plots"
echo
echo "done: $out (table_5_2.md, eval/, runs/, plots/, models/, collect.bag)"
