#!/usr/bin/env bash
# The morphology experiment (issue 18): for every shipped robot (its
# description in config/robots/, its plant predicted from the placement in
# config/plant_*.yaml; the thesis robot: its own plant) and the damaged
# four-motor robot: a collection of at most 5 minutes of robot time that
# steers back by the steps seen (any placement); the fit, checked against the
# plant's own table; the differential drive tuned on the robot for every
# assignment of its motors to the two sides (the thesis' sides, motors 0 and
# 1, reported too), in both command regimes; and the MDP on both models with
# one parameter file for every robot (config/mdp_step_any_robot.yaml,
# mdp_step_many_motors.yaml for three or four motors, mdp_any_robot.yaml for
# a new command at every pose). Every run starts with the robot's direction
# of travel along the path (prismbot_eval --start-facing travel).
#   bash tools/morphology_experiment.sh   (about 1.5 hours here; ROBOTS="a b" for some)
# Writes output/morphology/morphology.md (the tables), per robot its
# collection, models, tuned gains, each run's prismbot_eval --json and
# --trajectory files, and figure8_step.png, figure8_pose.png (trajectories).
# Paths (PATHS): the figure-8 and the two tuning-free paths
# (config/paths/rounded_square.csv, lopsided_figure8.csv) with one command per
# 0.5 s step on SEEDS evaluation seeds (default 10); with a command at every
# pose (a solve at every pose: the long part) POSE_PATHS (default the
# figure-8) on EP_SEEDS (default 3). Tuning on TUNE_SEEDS tuning seeds (default 3).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
source_workspace
out=${OUT:-$repo/output/morphology}
mkdir -p "$out"
bin=$ws/devel/lib/prismbot  # (its shared libraries too: do not rebuild while it runs)
robots=${ROBOTS:-prism_thesis prism_mirrored prism_staggered prism_three prism_four prism_four_damaged}
paths=${PATHS:-figure8 rounded_square lopsided_figure8}
start=(--start-facing travel)
args=()
for robot in $robots; do
  dir=$out/$robot
  mkdir -p "$dir/runs"
  case $robot in
    prism_thesis) plant=$repo/config/plant_default.yaml ;;
    prism_four_damaged) plant=$repo/config/plant_four_damaged.yaml ;;
    *) plant=$repo/config/plant_${robot#prism_}.yaml ;;
  esac
  motors=$(python3 -c "import yaml,sys; t=yaml.safe_load(open(sys.argv[1]))['table']; print(t.get('motors', 2))" "$plant")
  # The grid that fits in 5 minutes (prismbot.design.collection_plan says
  # why). The network plans over its own grid (mdp_step_many_motors.yaml's
  # levels: [], the model file's pwm_levels).
  read -r levels repeats < <(python3 -m prismbot.design.collection_plan "$motors")
  min=5
  mdp_step=$repo/config/mdp_step_any_robot.yaml
  [[ $motors -gt 2 ]] && mdp_step=$repo/config/mdp_step_many_motors.yaml
  mdp_pose=$repo/config/mdp_any_robot.yaml
  echo "== $robot ($motors motors, $plant)"
  "$bin/prismbot_sim_collect" --out "$dir/collect.bag" --plant "$plant" --seed 1 --return seen \
    --repeats "$repeats" --levels "$levels" --quiet
  python3 "$repo/scripts/fit_models" "$dir/collect.bag" --out "$dir/models" --no-plots \
    --min-samples "$min" --reference "$plant" 2>/dev/null | tail -n 3
  grep -E "^(REPRODUCES|DOES NOT)" "$dir/models/fit_report.txt" | cut -c1-160 || true
  rm -f "$dir"/dd*.yaml
  # The baseline, one command per step: every assignment; at every pose: the
  # best assignment's sides and the thesis' sides, tuned again for the regime.
  "$bin/prismbot_tune_diff_drive" --plant "$plant" --command-period 0.5 --assignments "${start[@]}" \
    --seeds "${TUNE_SEEDS:-3}" --params "$repo/config/diff_drive_step.yaml" --write "$dir/dd.yaml" |
    grep -v "^wrote" || true
  # No assignment completes the tuning path: the thesis robot's gains, to show how they fail.
  [[ -s $dir/dd.yaml ]] || cp "$repo/config/diff_drive_step.yaml" "$dir/dd.yaml"
  [[ -s $dir/dd_sides_0_1.yaml ]] || cp "$repo/config/diff_drive_step.yaml" "$dir/dd_sides_0_1.yaml"
  # At every pose: the best assignment tuned again for the regime; the thesis'
  # sides with the thesis robot's gains for it (config/diff_drive.yaml).
  python3 - "$repo/config/diff_drive.yaml" "$dir/dd.yaml" "$dir/dd_pose_base.yaml" <<'PY'
import sys, yaml
base, tuned, out = sys.argv[1:]
d = yaml.safe_load(open(base))
t = yaml.safe_load(open(tuned))["diff_drive"]
for k in ("left_motor", "right_motor", "steer_sign"):
    d["diff_drive"][k] = t.get(k, d["diff_drive"].get(k))
yaml.safe_dump(d, open(out, "w"))
PY
  "$bin/prismbot_tune_diff_drive" --plant "$plant" --command-period 0 "${start[@]}" \
    --seeds "${TUNE_SEEDS:-3}" --params "$dir/dd_pose_base.yaml" --write "$dir/dd_pose_best.yaml" \
    >/dev/null 2>&1 || cp "$dir/dd_pose_base.yaml" "$dir/dd_pose_best.yaml"
  for regime in step pose; do
    if [[ $regime == step ]]; then
      period=0.5 seeds=${SEEDS:-10} dd_best=$dir/dd.yaml dd_thesis=$dir/dd_sides_0_1.yaml mdp=$mdp_step
    else
      period=0 seeds=${EP_SEEDS:-3} dd_best=$dir/dd_pose_best.yaml
      dd_thesis=$repo/config/diff_drive.yaml mdp=$mdp_pose
    fi
    regime_paths=$paths
    [[ $regime == step ]] || regime_paths=${POSE_PATHS:-figure8}
    for path in $regime_paths; do
      where=()
      [[ $path == figure8 ]] || where=(--path "$repo/config/paths/$path.csv")
      run() {  # name, then prismbot_eval's options
        local name=$1
        shift
        "$bin/prismbot_eval" --seeds "$seeds" --command-period "$period" --plant "$plant" \
          "${start[@]}" "${where[@]}" --json --trajectory "$dir/runs/${regime}_${path}_$name.csv" \
          "$@" >"$dir/runs/${regime}_${path}_$name.json" 2>/dev/null
      }
      run dd_thesis_sides --params "$dd_thesis"
      run dd_best --params "$dd_best"
      for model in gaussian_table mlp; do
        run "mdp_$model" --controller mdp --params "$mdp" --model "$dir/models/$model.yaml"
      done
      echo "   $regime $path done"
    done
    python3 "$repo/scripts/plot_trajectories" "$dir/runs/${regime}_figure8_dd_best.csv" \
      "$dir/runs/${regime}_figure8_mdp_gaussian_table.csv" "$dir/runs/${regime}_figure8_mdp_mlp.csv" \
      --titles "$robot: diff drive, best sides" "MDP, Gaussian table" "MDP, network" \
      --out "$dir/figure8_$regime.png"
  done
  args+=(--robot "$robot" "$dir")
done
python3 "$repo/scripts/morphology_report" "${args[@]}" | tee "$out/morphology.md"
