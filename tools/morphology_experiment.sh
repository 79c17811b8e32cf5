#!/usr/bin/env bash
# The morphology experiment (issue 18, two-motor robots so far): for every
# robot description in config/robots/ with two motors, its plant predicted from
# the placement (scripts/plant_from_placement; the thesis robot: its own
# plant), a collection that steers back by the steps seen (any placement), the
# fit, the differential drive tuned on the robot with the thesis' sides and
# with them swapped, and the MDP on both models; one table in
# output/morphology/morphology.md.
#   bash tools/morphology_experiment.sh   (about 25 minutes here)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
source_workspace
out=${OUT:-$repo/output/morphology}
mkdir -p "$out"
bin=$ws/devel/lib/prismbot
args=(--seeds 10 --command-period 0.5 --json)
rows=()
for robot in prism_thesis prism_mirrored prism_staggered; do
  dir=$out/$robot
  mkdir -p "$dir"
  echo "== $robot"
  if [[ $robot == prism_thesis ]]; then
    plant=$repo/config/plant_default.yaml
  else
    plant=$dir/plant.yaml
    python3 "$repo/scripts/plant_from_placement" "$repo/config/robots/$robot.yaml" --out "$plant"
  fi
  "$bin/prismbot_sim_collect" --out "$dir/collect.bag" --plant "$plant" --seed 1 --return seen --quiet
  python3 "$repo/scripts/fit_models" "$dir/collect.bag" --out "$dir/models" --no-plots | tail -n 2
  for sign in 1 -1; do
    sed "s/  steer_sign: 1 /  steer_sign: $sign /" "$repo/config/diff_drive_step.yaml" >"$dir/dd_start_$sign.yaml"
    rm -f "$dir/dd_$sign.yaml"
    "$bin/prismbot_tune_diff_drive" --plant "$plant" --command-period 0.5 \
      --params "$dir/dd_start_$sign.yaml" --write "$dir/dd_$sign.yaml" | tail -n 1 || true
    # No gains complete the tuning path: keep the thesis robot's, to show how it fails.
    [[ -s $dir/dd_$sign.yaml ]] || cp "$dir/dd_start_$sign.yaml" "$dir/dd_$sign.yaml"
    "$bin/prismbot_eval" "${args[@]}" --plant "$plant" --params "$dir/dd_$sign.yaml" >"$dir/dd_$sign.json"
  done
  for model in gaussian_table mlp; do
    "$bin/prismbot_eval" "${args[@]}" --plant "$plant" --controller mdp \
      --model "$dir/models/$model.yaml" >"$dir/mdp_$model.json"
  done
  rows+=(--row "$robot" "$dir/collect.bag" "$dir/dd_1.json" "$dir/dd_-1.json" \
    "$dir/mdp_gaussian_table.json" "$dir/mdp_mlp.json")
done
python3 "$repo/scripts/morphology_report" "${rows[@]}" | tee "$out/morphology.md"
