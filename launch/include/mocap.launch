<launch>
  <!-- The OptiTrack listener nodelet (leaf). Loads into `manager`; publishes
       <robot>/pose and TF for every robot of bodies_file, and /diagnostics.
       Every parameter is documented in config/mocap.yaml. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="stream" default="natnet" doc="natnet or vrpn"/>
  <arg name="server" default="127.0.0.1" doc="Motive's PC; NatNet: empty = discovery"/>
  <arg name="local_address" default="" doc="this PC's IP on the mocap network"/>
  <arg name="connection" default="multicast" doc="NatNet: multicast or unicast"/>
  <arg name="command_port" default="1510" doc="NatNet command port"/>
  <arg name="data_port" default="1511" doc="NatNet multicast data port"/>
  <arg name="natnet_version" default="" doc="empty: as the server reports"/>
  <arg name="vrpn_port" default="3883"/>
  <arg name="vrpn_connection" default="tcp" doc="tcp or udp_callback"/>
  <arg name="up_axis" default="y" doc="Motive's streaming up axis: y (default) or z"/>
  <arg name="bodies_file" default="$(find prismbot)/config/mocap_bodies.yaml" doc="rigid bodies to robots"/>
  <arg name="rigid_body" default="" doc="with bodies_file empty: the one rigid body, published in this namespace"/>
  <arg name="params_file" default="$(find prismbot)/config/mocap.yaml" doc="all other parameters"/>

  <node pkg="nodelet" type="nodelet" name="mocap" args="load prismbot/Mocap $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param name="stream" value="$(arg stream)"/>
    <param name="server" type="str" value="$(arg server)"/>
    <param name="local_address" type="str" value="$(arg local_address)"/>
    <param name="connection" value="$(arg connection)"/>
    <param name="command_port" value="$(arg command_port)"/>
    <param name="data_port" value="$(arg data_port)"/>
    <param name="natnet_version" type="str" value="$(arg natnet_version)"/>
    <param name="vrpn_port" value="$(arg vrpn_port)"/>
    <param name="vrpn_connection" value="$(arg vrpn_connection)"/>
    <param name="up_axis" value="$(arg up_axis)"/>
    <param name="bodies_file" type="str" value="$(arg bodies_file)"/>
    <param name="rigid_body" type="str" value="$(arg rigid_body)"/>
  </node>
</launch>
