#!/usr/bin/env bash
# Makes the catkin workspace (.ws beside the sources, or $PRISMBOT_WS) and builds
# prismbot in it. Installs the Debian packages first unless PRISMBOT_SKIP_DEPS=1.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=${PRISMBOT_WS:-$repo/.ws}
# ROS Python and catkin live in Debian's interpreter, not a pyenv one on PATH.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

[[ ${PRISMBOT_SKIP_DEPS:-0} == 1 ]] || bash "$repo/tools/install_deps.sh"

mkdir -p "$ws/src"
[[ -L $ws/src/prismbot ]] || ln -sfn "$repo" "$ws/src/prismbot"
touch "$ws/CATKIN_IGNORE"  # the workspace lives in the sources; linters must not walk it
cd "$ws"
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
  -DCATKIN_ENABLE_TESTING=ON -j"$(nproc)" "$@"
