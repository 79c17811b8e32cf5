<launch>
  <!-- The OptiTrack listener nodelet (leaf). Loads into `manager`; publishes
       <robot>/pose and TF for every robot of bodies_file, and /diagnostics.
       Every parameter and its default is in config/mocap.yaml (params_file);
       an arg left empty keeps the file's value. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="params_file" default="$(find prismbot)/config/mocap.yaml" doc="the parameters"/>
  <arg name="bodies_file" default="$(find prismbot)/config/mocap_bodies.yaml" doc="rigid bodies to robots; empty: rigid_body"/>
  <arg name="rigid_body" default="" doc="with bodies_file empty: the one rigid body, published in this namespace"/>
  <arg name="yaw_offset" default="" doc="rad, with rigid_body: its x axis less the robot's forward (scripts/calibrate_body)"/>
  <arg name="stream" default="" doc="natnet or vrpn"/>
  <arg name="server" default="" doc="Motive's PC"/>
  <arg name="local_address" default="" doc="this PC's IP on the mocap network"/>
  <arg name="connection" default="" doc="NatNet: multicast or unicast"/>
  <arg name="command_port" default="" doc="NatNet command port"/>
  <arg name="data_port" default="" doc="NatNet multicast data port"/>
  <arg name="natnet_version" default="" doc="as the server reports unless given"/>
  <arg name="vrpn_port" default=""/>
  <arg name="vrpn_connection" default="" doc="tcp or udp_callback"/>
  <arg name="up_axis" default="" doc="Motive's streaming up axis: y or z"/>

  <node pkg="nodelet" type="nodelet" name="mocap" args="load prismbot/Mocap $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param name="bodies_file" type="str" value="$(arg bodies_file)"/>
    <param name="rigid_body" type="str" value="$(arg rigid_body)"/>
    <param if="$(eval yaw_offset != '')" name="yaw_offset" value="$(arg yaw_offset)"/>
    <param if="$(eval stream != '')" name="stream" value="$(arg stream)"/>
    <param if="$(eval server != '')" name="server" type="str" value="$(arg server)"/>
    <param if="$(eval local_address != '')" name="local_address" type="str" value="$(arg local_address)"/>
    <param if="$(eval connection != '')" name="connection" value="$(arg connection)"/>
    <param if="$(eval command_port != '')" name="command_port" value="$(arg command_port)"/>
    <param if="$(eval data_port != '')" name="data_port" value="$(arg data_port)"/>
    <param if="$(eval natnet_version != '')" name="natnet_version" type="str" value="$(arg natnet_version)"/>
    <param if="$(eval vrpn_port != '')" name="vrpn_port" value="$(arg vrpn_port)"/>
    <param if="$(eval vrpn_connection != '')" name="vrpn_connection" value="$(arg vrpn_connection)"/>
    <param if="$(eval up_axis != '')" name="up_axis" value="$(arg up_axis)"/>
  </node>
</launch>
