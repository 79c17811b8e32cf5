#!/usr/bin/env bash
# The morphology experiment (issue 18): for every shipped robot (its
# description in config/robots/, its plant predicted from the placement in
# config/plant_*.yaml; the thesis robot: its own plant) and the damaged
# four-motor robot, a collection of at most 5 minutes of robot time that
# steers back by the steps seen (any placement), the fit, the differential
# drive tuned on the robot for every assignment of its motors to the two sides
# (the thesis' sides, motors 0 and 1, reported too), and the MDP on both
# models; one table in output/morphology/morphology.md.
#   bash tools/morphology_experiment.sh   (about an hour here; ROBOTS="a b" for some)
# Figure-8, one command per 0.5 s step, 10 evaluation seeds; the tuning runs
# on TUNE_SEEDS tuning seeds (default 3: 12 assignments of a four-motor robot).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
source_workspace
out=${OUT:-$repo/output/morphology}
mkdir -p "$out"
bin=$ws/devel/lib/prismbot  # (its shared libraries too: do not rebuild while it runs)
args=(--seeds 10 --command-period 0.5 --json)
robots=${ROBOTS:-prism_thesis prism_mirrored prism_staggered prism_three prism_four prism_four_damaged}
rows=()
for robot in $robots; do
  dir=$out/$robot
  mkdir -p "$dir"
  case $robot in
    prism_thesis) plant=$repo/config/plant_default.yaml ;;
    prism_four_damaged) plant=$repo/config/plant_four_damaged.yaml ;;
    *) plant=$repo/config/plant_${robot#prism_}.yaml ;;
  esac
  motors=$(python3 -c "import yaml,sys; t=yaml.safe_load(open(sys.argv[1]))['table']; print(t.get('motors', 2))" "$plant")
  # Repeats per command so that the grid of 4 levels fits in 5 minutes:
  # 16 x 20, 64 x 6, 256 x 2 steps of 0.5 s (plus returns from the edge).
  case $motors in 2) repeats=20 min=5 ;; 3) repeats=6 min=5 ;; *) repeats=2 min=2 ;; esac
  mdp=$repo/config/mdp_step.yaml
  [[ $motors -gt 2 ]] && mdp=$repo/config/mdp_step_many_motors.yaml
  echo "== $robot ($motors motors, $plant)"
  "$bin/prismbot_sim_collect" --out "$dir/collect.bag" --plant "$plant" --seed 1 --return seen \
    --repeats "$repeats" --quiet
  python3 "$repo/scripts/fit_models" "$dir/collect.bag" --out "$dir/models" --no-plots \
    --min-samples "$min" 2>/dev/null | tail -n 3
  rm -f "$dir"/dd*.yaml
  "$bin/prismbot_tune_diff_drive" --plant "$plant" --command-period 0.5 --assignments \
    --seeds "${TUNE_SEEDS:-3}" --params "$repo/config/diff_drive_step.yaml" --write "$dir/dd.yaml" |
    grep -v "^wrote" || true
  # No assignment completes the tuning path: the thesis robot's gains, to show how they fail.
  [[ -s $dir/dd.yaml ]] || cp "$repo/config/diff_drive_step.yaml" "$dir/dd.yaml"
  [[ -s $dir/dd_sides_0_1.yaml ]] || cp "$repo/config/diff_drive_step.yaml" "$dir/dd_sides_0_1.yaml"
  "$bin/prismbot_eval" "${args[@]}" --plant "$plant" --params "$dir/dd_sides_0_1.yaml" >"$dir/dd_thesis_sides.json"
  "$bin/prismbot_eval" "${args[@]}" --plant "$plant" --params "$dir/dd.yaml" >"$dir/dd_best.json"
  for model in gaussian_table mlp; do
    "$bin/prismbot_eval" "${args[@]}" --plant "$plant" --controller mdp --params "$mdp" \
      --model "$dir/models/$model.yaml" >"$dir/mdp_$model.json"
  done
  rows+=(--row "$robot" "$dir/collect.bag" "$dir/dd_thesis_sides.json" "$dir/dd_best.json" \
    "$dir/dd.yaml" "$dir/mdp_gaussian_table.json" "$dir/mdp_mlp.json")
done
python3 "$repo/scripts/morphology_report" "${rows[@]}" | tee "$out/morphology.md"
