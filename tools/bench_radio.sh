#!/usr/bin/env bash
# Send rate, jitter and CPU of the radio driver at 100 Hz against the emulated
# Crazyradio (umockdev). Needs the workspace built (tools/build.sh).
#   bash tools/bench_radio.sh [--seconds 20] [--rate 100]
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
source_workspace
exec /usr/bin/python3 "$repo/scripts/bench_radio" "$@"
