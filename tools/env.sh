# Source this in your own shell to use the built workspace the way the tools
# do:   source tools/env.sh
# It puts Debian's ROS Python first on PATH (a pyenv python3 has no rospy),
# sources .ws/devel/setup.bash (or PRISMBOT_WS), and, where this machine's
# host name does not resolve, sets ROS_HOSTNAME=localhost and says so
# (otherwise rostest and roslaunch fail with "Unable to contact my own server").
# shellcheck shell=bash
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# shellcheck source=tools/workspace_env.sh
source "$repo/tools/workspace_env.sh"
if [[ -f $ws/devel/setup.bash ]]; then
  # shellcheck disable=SC1091
  source "$ws/devel/setup.bash"  # not source_workspace: it leaves `set -u` on
else
  echo "note: $ws is not built yet: bash tools/build.sh" >&2
fi
ros_network_check
