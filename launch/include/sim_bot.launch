<launch>
  <!-- The simulated Prism bot nodelet (leaf). Loads into `manager` in the
       current namespace; publishes pose, TF and /clock, takes cmd. Every
       parameter and its default is in config/sim_bot.yaml (params_file); an
       arg left empty keeps the file's value. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="params_file" default="$(find prismbot)/config/sim_bot.yaml" doc="the parameters"/>
  <arg name="plant_file" default="$(find prismbot)/config/plant_default.yaml" doc="the simulated robot (YAML)"/>
  <arg name="seed" default="" doc="random seed of the plant and motion capture"/>
  <arg name="speedup" default="" doc="sim seconds per wall second (0: as fast as possible)"/>
  <arg name="publish_clock" default="" doc="drive /clock (sim time); false runs on wall time"/>
  <arg name="start_x" default="" doc="start position, m, world frame"/>
  <arg name="start_y" default=""/>
  <arg name="start_yaw" default="" doc="start heading, rad"/>
  <arg name="world_frame" default=""/>

  <node pkg="nodelet" type="nodelet" name="sim_bot" args="load prismbot/SimBot $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param name="plant_file" value="$(arg plant_file)"/>
    <param if="$(eval seed != '')" name="seed" value="$(arg seed)"/>
    <param if="$(eval speedup != '')" name="speedup" value="$(arg speedup)"/>
    <param if="$(eval publish_clock != '')" name="publish_clock" value="$(arg publish_clock)"/>
    <param if="$(eval start_x != '')" name="start_x" value="$(arg start_x)"/>
    <param if="$(eval start_y != '')" name="start_y" value="$(arg start_y)"/>
    <param if="$(eval start_yaw != '')" name="start_yaw" value="$(arg start_yaw)"/>
    <param if="$(eval world_frame != '')" name="world_frame" value="$(arg world_frame)"/>
  </node>
</launch>
