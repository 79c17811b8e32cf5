#!/usr/bin/env bash
# Installs the Debian packages prismbot needs to build, run and test.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

PACKAGES=(
  # build system and message generation
  build-essential cmake catkin python3-catkin-pkg ros-message-generation
  ros-message-runtime python3-genmsg python3-gencpp python3-genpy catkin-lint
  clang-format
  # roscpp, nodelet, pluginlib, tf2, rosbag, rostest
  libroscpp-dev python3-rospy libnodeletlib-dev libnodelet-dev libnodeletlib-tools
  pluginlib-dev libtf2-ros-dev libtf2-dev libtf2-msgs-dev python3-tf2-ros
  librosbag-dev python3-rosbag librostest-dev python3-rostest
  python3-roslaunch python3-rosmaster python3-rostopic python3-rosnode
  python3-rosparam python3-rosgraph libros-rosgraph-msgs-dev rosbash
  # messages
  ros-std-msgs ros-geometry-msgs ros-nav-msgs ros-visualization-msgs ros-diagnostic-msgs
  ros-rosgraph-msgs ros-tf2-msgs
  libstd-msgs-dev python3-std-msgs libgeometry-msgs-dev python3-geometry-msgs
  libnav-msgs-dev python3-nav-msgs libvisualization-msgs-dev
  python3-visualization-msgs libdiagnostic-msgs-dev python3-diagnostic-msgs
  libdiagnostic-updater-dev
  # C++ libraries
  libeigen3-dev libyaml-cpp-dev libgtest-dev libusb-1.0-0-dev
  # Python libraries (Debian's, so /usr/bin/python3 sees rospy and numpy alike)
  python3-numpy python3-yaml python3-pytest python3-matplotlib python3-sklearn python3-tk
  # rviz and headless display for tests and screenshots
  rviz xvfb xauth imagemagick
  # USB emulation for the radio tests
  umockdev
  # libFuzzer with ASan/UBSan for the mocap parsers
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
[[ $(id -u) -eq 0 ]] || SUDO="sudo"
echo "install_deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
