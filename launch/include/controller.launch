<launch>
  <!-- The path-following controller nodelet (leaf). Loads into `manager` in the
       current namespace; takes pose, publishes cmd, tracking, reference_path,
       trail, plan. Its parameters and their defaults are in
       config/controller.yaml (params_file), its strategy's in
       strategy_params_file; an arg left empty keeps the files' value. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="controller" default="diff_drive" doc="strategy: diff_drive or mdp"/>
  <arg name="params_file" default="$(find prismbot)/config/$(arg controller).yaml" doc="strategy parameters"/>
  <arg name="robot_file" default="" doc="the robot description, config/robots/*.yaml (empty: the thesis robot)"/>
  <arg name="controller_params_file" default="$(find prismbot)/config/controller.yaml" doc="the nodelet's own parameters"/>
  <arg name="model_file" default="" doc="learned model for mdp (prismbot-model/1); empty: the params file's"/>
  <arg name="path_file" default="" doc="path CSV/YAML (x, y in m); empty: the figure-8"/>
  <arg name="path_closed" default="" doc="auto, true or false: whether path_file is closed"/>
  <arg name="figure8_a" default="" doc="figure-8 half-width, m"/>
  <arg name="figure8_b" default="" doc="figure-8 height, m"/>
  <arg name="command_period" default="" doc="s to hold each command; 0: a new one at every pose"/>
  <arg name="stale_timeout" default="" doc="s without a fresh pose before the motors stop"/>
  <arg name="pose_source" default="" doc="mocap (pose) or estimator (pose_estimate)"/>
  <arg name="path_offset" default="" doc="m added to every path point, [x, y] (robots side by side)"/>
  <arg name="world_frame" default=""/>

  <node pkg="nodelet" type="nodelet" name="controller" args="load prismbot/Controller $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg controller_params_file)"/>
    <rosparam command="load" file="$(arg params_file)"/>
    <param if="$(eval robot_file != '')" name="robot_file" value="$(arg robot_file)"/>
    <param name="controller" value="$(arg controller)"/>
    <param if="$(eval model_file != '')" name="mdp/model_file" value="$(arg model_file)"/>
    <param if="$(eval path_file != '')" name="path_file" value="$(arg path_file)"/>
    <param if="$(eval path_closed != '')" name="path_closed" type="str" value="$(arg path_closed)"/>
    <param if="$(eval figure8_a != '')" name="figure8_a" value="$(arg figure8_a)"/>
    <param if="$(eval figure8_b != '')" name="figure8_b" value="$(arg figure8_b)"/>
    <param if="$(eval command_period != '')" name="command_period" value="$(arg command_period)"/>
    <param if="$(eval stale_timeout != '')" name="stale_timeout" value="$(arg stale_timeout)"/>
    <param if="$(eval pose_source != '')" name="pose_source" value="$(arg pose_source)"/>
    <param if="$(eval world_frame != '')" name="world_frame" value="$(arg world_frame)"/>
    <rosparam if="$(eval path_offset != '')" param="path_offset" subst_value="true">$(arg path_offset)</rosparam>
  </node>
</launch>
