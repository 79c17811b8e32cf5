<launch>
  <!-- The simulated Prism bot nodelet (leaf). Loads into `manager` in the
       current namespace; publishes pose, TF and /clock, takes cmd. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="plant_file" default="$(find prismbot)/config/plant_default.yaml" doc="the simulated robot (YAML)"/>
  <arg name="seed" default="1" doc="random seed of the plant and motion capture"/>
  <arg name="speedup" default="10" doc="sim seconds per wall second (0: as fast as possible)"/>
  <arg name="publish_clock" default="true" doc="drive /clock (sim time); false runs on wall time"/>
  <arg name="start_x" default="0.3" doc="start position, m, world frame"/>
  <arg name="start_y" default="0.0"/>
  <arg name="start_yaw" default="1.5708" doc="start heading, rad"/>
  <arg name="world_frame" default="world"/>

  <node pkg="nodelet" type="nodelet" name="sim_bot" args="load prismbot/SimBot $(arg manager)"
        output="screen" required="true">
    <param name="plant_file" value="$(arg plant_file)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="speedup" value="$(arg speedup)"/>
    <param name="publish_clock" value="$(arg publish_clock)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
  </node>
</launch>
