<?xml version="1.0"?>
<package format="3">
  <name>prismbot</name>
  <version>0.1.0</version>
  <description>
    Learning to control a Prism bot: a vibration-driven, two-motor robot on
    Crazyflie 2.0 electronics, tracked by OptiTrack. A simulated robot, path
    following with a differential-drive baseline and an MDP planner on learned
    motion models, and the tools to record and fit those models.
  </description>
  <maintainer email="dev@prismbot.invalid">prismbot developers</maintainer>
  <license file="LICENSE">BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <!-- the installed headers include Eigen and yaml-cpp: users build against them too -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <build_depend>pkg-config</build_depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <depend>libusb-1.0-dev</depend>

  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag_storage</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>diagnostic_updater</depend>
  <depend>sensor_msgs</depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <exec_depend>rosparam</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>
  <exec_depend>python3-optuna</exec_depend>
  <exec_depend>python3-tk</exec_depend>
  <!-- scripts/rig (prismbot.rig): a Crazyradio answered live through umockdev's ioctl handler -->
  <exec_depend>umockdev</exec_depend>
  <exec_depend>gir1.2-umockdev-1.0</exec_depend>
  <exec_depend>python3-gi</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>iproute2</test_depend>
  <!-- tools/test_install.sh: that the install opens no file of the source tree -->
  <test_depend>strace</test_depend>
  <!-- the tests' tools: style checks, a virtual display for rviz, the parsers' fuzzers -->
  <test_depend>python3-catkin-lint</test_depend>
  <test_depend>clang-format</test_depend>
  <test_depend>xvfb</test_depend>
  <test_depend>xauth</test_depend>
  <test_depend>imagemagick</test_depend>
  <test_depend>clang-14</test_depend>
  <test_depend>libclang-rt-14-dev</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelets.xml"/>
  </export>
</package>
