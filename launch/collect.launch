<launch>
  <!-- A system-identification run recorded with rosbag: the collector sends
       every PWM pair of the grid for one step each, shuffled, repeated, and
       keeps the robot inside the tracked area. sim:=true stands the simulated
       robot in for radio, mocap and robot; sim:=false drives the real robot
       through the radio and motion-capture nodelets (args as in experiment.launch).
       An arg left empty keeps the default in config/<nodelet>.yaml. -->
  <arg name="sim" default="true"/>
  <arg name="robot" default="prismbot" doc="namespace of the robot's topics"/>
  <arg name="bag" default="$(env HOME)/.ros/prismbot_collect.bag" doc="bag to record"/>
  <arg name="record" default="true"/>
  <arg name="repeats" default=""/>
  <arg name="commands_file" default="" doc="a design's commands instead of the levels' grid (each sent repeats times)"/>
  <arg name="levels" default=""/>
  <arg name="seed" default=""/>
  <arg name="plant_file" default="$(find prismbot)/config/plant_default.yaml"/>
  <arg name="exit_when_done" default="true" doc="end the launch when the schedule is complete"/>
  <arg name="speedup" default="5" doc="sim only: sim seconds per wall second (more makes the step timing jitter)"/>

  <arg name="radio_uri" default="" doc="hardware: radio://index/channel/rate[/address]"/>
  <arg name="firmware" default="" doc="hardware: prism or stock (NO watchdog)"/>
  <arg name="robot_file" default="" doc="the robot description, config/robots/*.yaml (empty: the thesis robot)"/>
  <arg name="mocap_stream" default="" doc="hardware: natnet or vrpn"/>
  <arg name="mocap_server" default="" doc="hardware: Motive's PC"/>
  <arg name="local_address" default="" doc="hardware: this PC's IP on the mocap network"/>
  <arg name="mocap_connection" default="" doc="hardware, NatNet: multicast or unicast"/>
  <arg name="command_port" default=""/>
  <arg name="data_port" default=""/>
  <arg name="vrpn_port" default=""/>
  <arg name="up_axis" default="" doc="hardware: Motive's streaming up axis"/>
  <arg name="rigid_body" default="$(arg robot)" doc="hardware: the robot's rigid-body name in Motive"/>
  <arg name="yaw_offset" default="" doc="hardware: rad: the rigid body's x axis less the robot's forward (scripts/calibrate_body)"/>

  <param if="$(arg sim)" name="/use_sim_time" value="true"/>
  <group ns="$(arg robot)">
    <group if="$(arg sim)">
      <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
      <include file="$(find prismbot)/launch/include/sim_bot.launch">
        <arg name="plant_file" value="$(arg plant_file)"/>
        <arg name="seed" value="$(arg seed)"/>
        <arg name="speedup" value="$(arg speedup)"/>
        <arg name="start_x" value="0.0"/>
        <arg name="start_yaw" value="0.0"/>
      </include>
    </group>
    <group unless="$(arg sim)">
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
    </group>
    <include file="$(find prismbot)/launch/include/collector.launch">
      <arg name="robot_file" value="$(arg robot_file)"/>
      <arg name="repeats" value="$(arg repeats)"/>
      <arg name="commands_file" value="$(arg commands_file)"/>
      <arg name="levels" value="$(arg levels)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="exit_when_done" value="$(arg exit_when_done)"/>
      <arg name="min_subscribers" value="$(eval 1 if record else 0)"/>
    </include>
    <node if="$(arg record)" pkg="rosbag" type="record" name="record" output="log"
          args="-O $(arg bag) /$(arg robot)/cmd /$(arg robot)/pose /$(arg robot)/excitation /$(arg robot)/radio_link /$(arg robot)/imu /$(arg robot)/battery /diagnostics /tf"/>
  </group>
</launch>
