#!/usr/bin/env bash
# Installs the Debian packages prismbot needs to build, run and test: every
# dependency in package.xml (the one list), each rosdep key resolved to
# Debian's own ROS 1 packages below. A key with no resolution stops the script,
# so package.xml and what is installed cannot drift apart.
# Idempotent: packages already present are skipped.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# rosdep key -> Debian 12 packages (keys not listed install the package of that name)
declare -A DEBIAN=(
  [catkin]="catkin python3-catkin-pkg build-essential cmake"
  [message_generation]="ros-message-generation python3-genmsg python3-gencpp python3-genpy"
  [message_runtime]="ros-message-runtime"
  [eigen]="libeigen3-dev"
  [yaml-cpp]="libyaml-cpp-dev"
  [libusb-1.0-dev]="libusb-1.0-0-dev"
  [roscpp]="libroscpp-dev"
  [roslib]="libroslib-dev python3-rospkg"
  [nodelet]="libnodeletlib-dev libnodelet-dev libnodeletlib-tools"
  [pluginlib]="pluginlib-dev"
  [std_msgs]="ros-std-msgs libstd-msgs-dev python3-std-msgs"
  [geometry_msgs]="ros-geometry-msgs libgeometry-msgs-dev python3-geometry-msgs"
  [nav_msgs]="ros-nav-msgs libnav-msgs-dev python3-nav-msgs"
  [visualization_msgs]="ros-visualization-msgs libvisualization-msgs-dev python3-visualization-msgs"
  [diagnostic_msgs]="ros-diagnostic-msgs libdiagnostic-msgs-dev python3-diagnostic-msgs"
  [rosgraph_msgs]="ros-rosgraph-msgs libros-rosgraph-msgs-dev"
  [tf2_ros]="libtf2-ros-dev libtf2-dev python3-tf2-ros"
  [tf2_msgs]="ros-tf2-msgs libtf2-msgs-dev"
  [rosbag_storage]="librosbag-dev"
  [dynamic_reconfigure]="libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure"
  [diagnostic_updater]="libdiagnostic-updater-dev python3-diagnostic-updater"
  [sensor_msgs]="ros-sensor-msgs libsensor-msgs-dev python3-sensor-msgs"
  [rospy]="python3-rospy"
  [rosbag]="python3-rosbag"
  [roslaunch]="python3-roslaunch python3-rosmaster python3-rosgraph"
  [rostopic]="python3-rostopic"
  [rosnode]="python3-rosnode"
  [rosparam]="python3-rosparam"
  [rostest]="librostest-dev python3-rostest"
  [gtest]="libgtest-dev"
  [python3-catkin-lint]="catkin-lint"
)

# Every <*depend> of package.xml, in order, without repeats.
mapfile -t keys < <(sed -n 's/.*<\(build_\|buildtool_\|exec_\|test_\|\)depend>\([^<]*\)<.*/\2/p' \
  "$repo/package.xml" | awk '!seen[$0]++')
PACKAGES=()
for key in "${keys[@]}"; do
  # shellcheck disable=SC2206
  PACKAGES+=(${DEBIAN[$key]:-$key})
done

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install_deps: all ${#PACKAGES[@]} packages of package.xml's ${#keys[@]} dependencies present"
  exit 0
fi
SUDO=()
if [[ $(id -u) -ne 0 ]]; then
  if ! command -v sudo >/dev/null; then
    echo "install_deps: not root and no sudo; as root run: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  SUDO=(sudo env DEBIAN_FRONTEND=noninteractive)  # sudo drops the variable otherwise
fi
export DEBIAN_FRONTEND=noninteractive
echo "install_deps: installing ${#missing[@]} packages: ${missing[*]}"
log=$(mktemp "${TMPDIR:-/tmp}/prismbot_install_deps.XXXXXX.log")
echo "install_deps: apt-get update (full output: $log)"
"${SUDO[@]}" apt-get update >"$log" 2>&1 || {
  echo "install_deps: apt-get update failed; the last lines of $log:" >&2
  tail -n 20 "$log" >&2
  exit 1
}
# Progress: apt's own "Setting up" lines, counted (their dependencies come too).
status=0
"${SUDO[@]}" apt-get install -y --no-install-recommends "${missing[@]}" 2>&1 | tee -a "$log" |
  awk '/^Setting up /{n++; printf "install_deps: [%d] %s\n", n, $0; fflush()}' || status=$?
if ((status != 0)) || ! "${SUDO[@]}" dpkg-query -W "${missing[@]}" >/dev/null 2>&1; then
  echo "install_deps: apt-get install failed; the last lines of $log:" >&2
  tail -n 30 "$log" >&2
  exit 1
fi
echo "install_deps: done"
