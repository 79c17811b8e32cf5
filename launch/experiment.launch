<launch>
  <!-- The real Prism bot following a path: radio, motion capture and the
       controller in one nodelet manager in the robot's namespace, the run
       recorded with rosbag, rviz. Wall time (no /clock). An arg left empty keeps
       the default in config/<nodelet>.yaml. -->
  <arg name="robot" default="prismbot" doc="the robot's namespace, frame prefix and (by default) Motive rigid body"/>
  <arg name="radio_uri" default="" doc="radio://index/channel/rate[/address]"/>
  <arg name="firmware" default="" doc="prism (has a watchdog) or stock (NO watchdog)"/>
  <arg name="robot_file" default="" doc="the robot description, config/robots/*.yaml (empty: the thesis robot)"/>
  <arg name="mocap_stream" default="" doc="natnet or vrpn"/>
  <arg name="mocap_server" default="" doc="Motive's PC (IPv4)"/>
  <arg name="local_address" default="" doc="this PC's IP on the mocap network"/>
  <arg name="mocap_connection" default="" doc="NatNet: multicast or unicast"/>
  <arg name="command_port" default="" doc="NatNet command port"/>
  <arg name="data_port" default="" doc="NatNet data port"/>
  <arg name="vrpn_port" default=""/>
  <arg name="up_axis" default="" doc="Motive's streaming up axis: y (default) or z"/>
  <arg name="rigid_body" default="$(arg robot)" doc="the robot's rigid-body name in Motive"/>
  <arg name="yaw_offset" default="" doc="rad: the rigid body's x axis less the robot's forward (scripts/calibrate_body)"/>
  <arg name="controller" default="diff_drive" doc="diff_drive or mdp"/>
  <arg name="params_file" default="$(find prismbot)/config/$(arg controller).yaml"/>
  <arg name="model_file" default="" doc="learned model for mdp (from fit_models)"/>
  <arg name="path_file" default="" doc="path CSV/YAML in the world frame; empty: the figure-8"/>
  <arg name="command_period" default="" doc="s per command; 0: a new one at every pose"/>
  <arg name="estimator" default="false"
       doc="drive on the pose estimate (motion capture, gyro and the model fused: through occlusions) rather than the motion capture's pose"/>
  <arg name="estimator_model_file" default="$(find prismbot)/config/models/main_job_gaussian_table.yaml"
       doc="the learned model the estimator predicts each command's motion with"/>
  <arg name="record" default="true" doc="record the run with rosbag"/>
  <arg name="bag_prefix" default="$(env HOME)/.ros/prismbot_run" doc="rosbag -o prefix (a date is appended)"/>
  <arg name="rviz" default="true"/>

  <group ns="$(arg robot)">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/hardware.launch">
      <arg name="robot_file" value="$(arg robot_file)"/>
      <arg name="robot" value="$(arg robot)"/>
      <arg name="radio_uri" value="$(arg radio_uri)"/>
      <arg name="firmware" value="$(arg firmware)"/>
      <arg name="mocap_stream" value="$(arg mocap_stream)"/>
      <arg name="mocap_server" value="$(arg mocap_server)"/>
      <arg name="local_address" value="$(arg local_address)"/>
      <arg name="mocap_connection" value="$(arg mocap_connection)"/>
      <arg name="command_port" value="$(arg command_port)"/>
      <arg name="data_port" value="$(arg data_port)"/>
      <arg name="vrpn_port" value="$(arg vrpn_port)"/>
      <arg name="up_axis" value="$(arg up_axis)"/>
      <arg name="rigid_body" value="$(arg rigid_body)"/>
      <arg name="yaw_offset" value="$(arg yaw_offset)"/>
    </include>
    <include if="$(arg estimator)" file="$(find prismbot)/launch/include/estimator.launch">
      <arg name="robot_file" value="$(arg robot_file)"/>
      <arg name="model_file" value="$(arg estimator_model_file)"/>
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="pose_source" value="$(eval 'estimator' if estimator else '')"/>
      <arg name="robot_file" value="$(arg robot_file)"/>
      <arg name="controller" value="$(arg controller)"/>
      <arg name="params_file" value="$(arg params_file)"/>
      <arg name="model_file" value="$(arg model_file)"/>
      <arg name="path_file" value="$(arg path_file)"/>
      <arg name="command_period" value="$(arg command_period)"/>
    </include>
    <node if="$(arg record)" pkg="rosbag" type="record" name="record" output="log"
          args="-o $(arg bag_prefix) /$(arg robot)/cmd /$(arg robot)/pose /$(arg robot)/tracking /$(arg robot)/radio_link /$(arg robot)/plan /$(arg robot)/imu /$(arg robot)/battery /$(arg robot)/pose_estimate /diagnostics /tf"/>
  </group>
  <include if="$(arg rviz)" file="$(find prismbot)/launch/include/rviz.launch"/>
</launch>
