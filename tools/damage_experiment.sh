#!/usr/bin/env bash
# Re-learning after damage (thesis figure 5.13): a robot with a replaced leg
# (config/plant_damaged_leg.yaml). In one report (damage_report.md): the tuned
# differential drive with its old gains on the intact and the damaged robot,
# the MDP on the models of the intact robot, and the MDP after a fresh
# collection and fit on the damaged robot, with the robot time that took.
#   bash tools/damage_experiment.sh [OLD_MODEL_DIR]   (default: output/models of the main job)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
source_workspace
old=${1:-$repo/output/models}
out=${OUT:-$repo/output/damage}
damaged=$repo/config/plant_damaged_leg.yaml
eval=$ws/devel/lib/prismbot/prismbot_eval
args=(--seeds 10 --command-period 0.5 --json)
mkdir -p "$out"
for f in gaussian_table mlp; do
  [[ -f $old/$f.yaml ]] || { echo "damage_experiment: no $old/$f.yaml (run the main job first)" >&2; exit 1; }
done
echo "== the tuned differential drive, old gains: intact robot, damaged robot"
"$eval" "${args[@]}" >"$out/dd_intact.json"
"$eval" "${args[@]}" --plant "$damaged" >"$out/dd_damaged.json"
echo "== the MDP on the intact robot's models, damaged robot"
"$eval" "${args[@]}" --plant "$damaged" --controller mdp --model "$old/gaussian_table.yaml" >"$out/mdp_table_old.json"
"$eval" "${args[@]}" --plant "$damaged" --controller mdp --model "$old/mlp.yaml" >"$out/mdp_net_old.json"
echo "== the MDP on the intact robot's models, learning while it runs (config/mdp_step_learn.yaml)"
learn=(--params "$repo/config/mdp_step_learn.yaml")
"$eval" "${args[@]}" --plant "$damaged" --controller mdp --model "$old/gaussian_table.yaml" "${learn[@]}" >"$out/mdp_table_learn.json"
"$eval" "${args[@]}" --plant "$damaged" --controller mdp --model "$old/mlp.yaml" "${learn[@]}" >"$out/mdp_net_learn.json"
echo "== a fresh collection on the damaged robot, and the fit"
"$ws/devel/lib/prismbot/prismbot_sim_collect" --out "$out/collect_damaged.bag" --plant "$damaged" --seed 2 --quiet
python3 "$repo/scripts/fit_models" "$out/collect_damaged.bag" --out "$out/models" --no-plots | tail -n 3
echo "== the MDP on the fresh models, damaged robot"
"$eval" "${args[@]}" --plant "$damaged" --controller mdp --model "$out/models/gaussian_table.yaml" >"$out/mdp_table_new.json"
"$eval" "${args[@]}" --plant "$damaged" --controller mdp --model "$out/models/mlp.yaml" >"$out/mdp_net_new.json"
echo
python3 "$repo/scripts/damage_report" --collection "$out/collect_damaged.bag" \
  --row "diff drive (old gains)" intact "$out/dd_intact.json" \
  --row "diff drive (old gains)" damaged "$out/dd_damaged.json" \
  --row "MDP, old Gaussian table" damaged "$out/mdp_table_old.json" \
  --row "MDP, old network" damaged "$out/mdp_net_old.json" \
  --row "MDP, old Gaussian table, learning while it runs" damaged "$out/mdp_table_learn.json" \
  --row "MDP, old network, learning while it runs" damaged "$out/mdp_net_learn.json" \
  --row "MDP, re-fitted Gaussian table" damaged "$out/mdp_table_new.json" \
  --row "MDP, re-fitted network" damaged "$out/mdp_net_new.json" | tee "$out/damage_report.md"
echo
echo "== the weakening battery (config/plant_weak_battery.yaml), 3 laps: learning while it runs"
battery=(--seeds 10 --laps 3 --command-period 0.5 --plant "$repo/config/plant_weak_battery.yaml")
{
  echo
  echo "Weakening battery (config/plant_weak_battery.yaml), 3 laps, 10 seeds:"
  printf '%-44s' "diff drive (old gains)"; "$eval" "${battery[@]}" | grep " mean"
  printf '%-44s' "MDP, Gaussian table"; "$eval" "${battery[@]}" --controller mdp --model "$old/gaussian_table.yaml" | grep " mean"
  printf '%-44s' "MDP, Gaussian table, learning while it runs"; "$eval" "${battery[@]}" --controller mdp \
    --model "$old/gaussian_table.yaml" "${learn[@]}" | grep " mean"
} | tee -a "$out/damage_report.md"
