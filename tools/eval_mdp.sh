#!/usr/bin/env bash
# The MDP controller against the tuned differential drive, 10 evaluation seeds:
# the figure-8 and the paths nothing was tuned on, both command regimes, the
# Gaussian table and the network of a fit (default: the main job's, output/models).
#   bash tools/eval_mdp.sh [MODEL_DIR] [--quick]   (--quick: the step regime only)
# The planner's solve time is charged as prismbot_eval's --planner-time says:
# PLANNER_TIME=measured (default: each solve's wall time), 0 (instant, as
# before issue 17) or seconds per solve; its solves and overruns are printed
# under each MDP row.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
models=${1:-$repo/output/models}
eval=${PRISMBOT_WS:-$repo/.ws}/devel/lib/prismbot/prismbot_eval
regimes=("0.5" "0")
[[ "${2:-}" == "--quick" ]] && regimes=("0.5")
for period in "${regimes[@]}"; do
  for path in figure-8 "$repo/config/paths/rounded_square.csv" "$repo/config/paths/lopsided_figure8.csv"; do
    args=(--command-period "$period" --planner-time "${PLANNER_TIME:-measured}")
    [[ "$path" != figure-8 ]] && args+=(--path "$path")
    echo "== $(basename "$path"), command period $period s (0: a new command at every pose)"
    "$eval" "${args[@]}" | grep " mean "
    for model in gaussian_table mlp; do
      printf '%-16s' "$model:"
      "$eval" --controller mdp --model "$models/$model.yaml" "${args[@]}" | grep -E " mean |planner:"
    done
  done
done
