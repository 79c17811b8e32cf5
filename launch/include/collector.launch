<launch>
  <!-- The system-identification collector (leaf), as a node in the current
       namespace: when its schedule is complete it stops the motors and exits,
       which ends the launch (required). Every parameter and its default is in
       config/collector.yaml (params_file); an arg left empty keeps the file's value. -->
  <arg name="params_file" default="$(find prismbot)/config/collector.yaml" doc="the parameters"/>
  <arg name="robot_file" default="" doc="the robot description, config/robots/*.yaml (empty: the thesis robot)"/>
  <arg name="levels" default="" doc="PWM levels on each motor, e.g. [0, 15000, 30000]"/>
  <arg name="repeats" default="" doc="usable steps per PWM pair"/>
  <arg name="commands_file" default="" doc="a design's commands instead of the levels' grid"/>
  <arg name="step" default="" doc="s each command is held (the model's dt)"/>
  <arg name="seed" default="" doc="shuffle seed"/>
  <arg name="x_min" default="" doc="tracked area, m, world frame"/>
  <arg name="x_max" default=""/>
  <arg name="y_min" default=""/>
  <arg name="y_max" default=""/>
  <arg name="margin" default="" doc="m from an edge where the robot is steered back"/>
  <arg name="stale_timeout" default="" doc="s without a fresh pose before the motors stop"/>
  <arg name="min_subscribers" default="" doc="subscribers on excitation (the recorder) to wait for"/>
  <arg name="exit_when_done" default="" doc="exit (and so end the launch) when the schedule is complete"/>

  <node pkg="prismbot" type="collector_node" name="collector" output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param if="$(eval robot_file != '')" name="robot_file" value="$(arg robot_file)"/>
    <rosparam if="$(eval levels != '')" param="levels" subst_value="true">$(arg levels)</rosparam>
    <param if="$(eval repeats != '')" name="repeats" value="$(arg repeats)"/>
    <param if="$(eval commands_file != '')" name="commands_file" type="str" value="$(arg commands_file)"/>
    <param if="$(eval step != '')" name="step" value="$(arg step)"/>
    <param if="$(eval seed != '')" name="seed" value="$(arg seed)"/>
    <param if="$(eval x_min != '')" name="area/x_min" value="$(arg x_min)"/>
    <param if="$(eval x_max != '')" name="area/x_max" value="$(arg x_max)"/>
    <param if="$(eval y_min != '')" name="area/y_min" value="$(arg y_min)"/>
    <param if="$(eval y_max != '')" name="area/y_max" value="$(arg y_max)"/>
    <param if="$(eval margin != '')" name="area/margin" value="$(arg margin)"/>
    <param if="$(eval stale_timeout != '')" name="stale_timeout" value="$(arg stale_timeout)"/>
    <param if="$(eval exit_when_done != '')" name="shutdown_when_done" value="$(arg exit_when_done)"/>
    <param if="$(eval min_subscribers != '')" name="min_subscribers" value="$(arg min_subscribers)"/>
  </node>
</launch>
