<launch>
  <!-- The real robot's two ends in its namespace: the radio driver (cmd -> the
       Crazyradio) and the OptiTrack listener (Motive -> pose, TF), loaded
       into `manager`. Included by experiment.launch and collect.launch. An arg
       left empty keeps the default of config/radio.yaml or config/mocap.yaml. -->
  <arg name="manager" default="manager"/>
  <arg name="robot" default="prismbot" doc="the robot's namespace and frame prefix"/>
  <arg name="radio_uri" default="" doc="radio://index/channel/rate[/address]"/>
  <arg name="firmware" default="" doc="prism (has a watchdog) or stock (NO watchdog)"/>
  <arg name="robot_file" default="" doc="the robot description, config/robots/*.yaml (empty: the thesis robot)"/>
  <arg name="mocap_stream" default="" doc="natnet or vrpn"/>
  <arg name="mocap_server" default="" doc="Motive's PC"/>
  <arg name="local_address" default="" doc="this PC's IP on the mocap network"/>
  <arg name="mocap_connection" default="" doc="NatNet: multicast or unicast"/>
  <arg name="command_port" default=""/>
  <arg name="data_port" default=""/>
  <arg name="vrpn_port" default=""/>
  <arg name="up_axis" default="" doc="Motive's streaming up axis"/>
  <arg name="rigid_body" default="$(arg robot)" doc="the robot's rigid-body name in Motive"/>
  <arg name="yaw_offset" default="" doc="rad: the rigid body's x axis less the robot's forward (scripts/calibrate_body)"/>

  <include file="$(find prismbot)/launch/include/radio.launch">
    <arg name="robot_file" value="$(arg robot_file)"/>
    <arg name="uri" value="$(arg radio_uri)"/>
    <arg name="firmware" value="$(arg firmware)"/>
  </include>
  <include file="$(find prismbot)/launch/include/mocap.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="stream" value="$(arg mocap_stream)"/>
    <arg name="server" value="$(arg mocap_server)"/>
    <arg name="local_address" value="$(arg local_address)"/>
    <arg name="connection" value="$(arg mocap_connection)"/>
    <arg name="command_port" value="$(arg command_port)"/>
    <arg name="data_port" value="$(arg data_port)"/>
    <arg name="vrpn_port" value="$(arg vrpn_port)"/>
    <arg name="up_axis" value="$(arg up_axis)"/>
    <arg name="bodies_file" value=""/>
    <arg name="rigid_body" value="$(arg rigid_body)"/>
    <arg name="yaw_offset" value="$(arg yaw_offset)"/>
  </include>
</launch>
