<launch>
  <!-- The system-identification collector (leaf), as a node in the current
       namespace: when its schedule is complete it stops the motors and exits,
       which ends the launch (required). -->
  <arg name="levels" default="[0, 10000, 20000, 30000]" doc="PWM levels on each motor"/>
  <arg name="repeats" default="20" doc="usable steps per PWM pair"/>
  <arg name="step" default="0.5" doc="s each command is held (the model's dt)"/>
  <arg name="seed" default="1" doc="shuffle seed"/>
  <arg name="x_min" default="-0.4" doc="tracked area, m, world frame"/>
  <arg name="x_max" default="0.4"/>
  <arg name="y_min" default="-0.3"/>
  <arg name="y_max" default="0.3"/>
  <arg name="margin" default="0.08" doc="m from an edge where the robot is steered back"/>
  <arg name="stale_timeout" default="0.2" doc="s without a fresh pose before the motors stop"/>
  <arg name="min_subscribers" default="1" doc="subscribers on excitation (the recorder) to wait for"/>
  <arg name="exit_when_done" default="true" doc="exit (and so end the launch) when the schedule is complete"/>

  <node pkg="prismbot" type="collector_node" name="collector" output="screen" required="true">
    <rosparam param="levels" subst_value="true">$(arg levels)</rosparam>
    <param name="repeats" value="$(arg repeats)"/>
    <param name="step" value="$(arg step)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="area/x_min" value="$(arg x_min)"/>
    <param name="area/x_max" value="$(arg x_max)"/>
    <param name="area/y_min" value="$(arg y_min)"/>
    <param name="area/y_max" value="$(arg y_max)"/>
    <param name="area/margin" value="$(arg margin)"/>
    <param name="stale_timeout" value="$(arg stale_timeout)"/>
    <param name="shutdown_when_done" value="$(arg exit_when_done)"/>
    <param name="min_subscribers" value="$(arg min_subscribers)"/>
  </node>
</launch>
