# Sourced by the tools after they set `repo`: Debian's ROS first on PATH (the
# pyenv python3 has no rospy), `ws` the catkin workspace (PRISMBOT_WS, default
# .ws in the repository), and its devel/setup.bash sourced.
ws=${PRISMBOT_WS:-$repo/.ws}
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

source_workspace() {
  set +u  # catkin's setup scripts read unset variables
  # shellcheck disable=SC1091
  source "$ws/devel/setup.bash"
  set -u
}

# A virtual display for rviz: Xvfb picks a free display number itself
# (-displayfd writes it once it listens), so two runs starting together on one
# machine cannot take the same one. Its pid is in xvfb_pid, for the caller's
# exit trap to kill.
start_virtual_display() {
  local number_file
  number_file=$(mktemp "${TMPDIR:-/tmp}/prismbot_xvfb.XXXXXX")
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$number_file" >/dev/null 2>&1 &
  xvfb_pid=$!
  local tries=0
  while [[ ! -s $number_file ]] && kill -0 "$xvfb_pid" 2>/dev/null && ((tries++ < 200)); do
    sleep 0.05  # polling Xvfb's answer, at most 10 s
  done
  if [[ ! -s $number_file ]]; then
    echo "error: Xvfb did not start (rviz's tests need it)" >&2
    rm -f "$number_file"
    return 1
  fi
  export DISPLAY=":$(head -n1 "$number_file")"
  rm -f "$number_file"
}

# ROS reaches its own nodes by this machine's host name; a minimal image or a
# container often cannot resolve it ("Unable to contact my own server"). Then
# use the loopback address, and say so; a ROS_HOSTNAME or ROS_IP already set
# wins. roslaunch itself needs "localhost" to resolve (its local machine is
# named so); where even that fails (a debootstrapped system has no
# /etc/hosts), say how to fix it and return 1: nothing can work around it.
ros_network_check() {
  if ! getent hosts localhost >/dev/null 2>&1; then
    echo "error: 'localhost' does not resolve (no /etc/hosts entry?), and roslaunch cannot" \
      "start without it. As root: echo '127.0.0.1 localhost' >> /etc/hosts" >&2
    return 1
  fi
  [[ -n ${ROS_HOSTNAME:-}${ROS_IP:-} ]] && return 0
  local name
  name=$(hostname 2>/dev/null || echo localhost)
  getent hosts "$name" >/dev/null 2>&1 && return 0
  export ROS_HOSTNAME=localhost
  echo "note: this machine's host name '$name' does not resolve; ROS_HOSTNAME=localhost" \
    "(set ROS_HOSTNAME or ROS_IP yourself to reach other machines)" >&2
}
