<launch>
  <!-- The path-following controller nodelet (leaf). Loads into `manager` in the
       current namespace; takes pose, publishes cmd, tracking, reference_path, trail, plan. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="controller" default="diff_drive" doc="strategy: diff_drive or mdp"/>
  <arg name="params_file" default="$(find prismbot)/config/$(arg controller).yaml" doc="strategy parameters"/>
  <arg name="model_file" default="" doc="learned model for mdp (prismbot-model/1); empty: the params file's"/>
  <arg name="path_file" default="" doc="path CSV/YAML (x, y in m); empty: the figure-8"/>
  <arg name="figure8_a" default="0.3" doc="figure-8 half-width, m"/>
  <arg name="figure8_b" default="0.3" doc="figure-8 height, m"/>
  <arg name="command_period" default="0.0" doc="s to hold each command; 0: a new one at every pose"/>
  <arg name="stale_timeout" default="0.2" doc="s without a fresh pose before the motors stop"/>
  <arg name="path_offset" default="[0.0, 0.0]" doc="m added to every path point (robots side by side)"/>
  <arg name="world_frame" default="world"/>

  <node pkg="nodelet" type="nodelet" name="controller" args="load prismbot/Controller $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param name="controller" value="$(arg controller)"/>
    <param if="$(eval model_file != '')" name="mdp/model_file" value="$(arg model_file)"/>
    <param name="path_file" value="$(arg path_file)"/>
    <param name="figure8_a" value="$(arg figure8_a)"/>
    <param name="figure8_b" value="$(arg figure8_b)"/>
    <param name="command_period" value="$(arg command_period)"/>
    <param name="stale_timeout" value="$(arg stale_timeout)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <rosparam param="path_offset" subst_value="true">$(arg path_offset)</rosparam>
  </node>
</launch>
