<launch>
  <!-- A system-identification run recorded with rosbag: the collector sends
       every PWM pair of the grid for one step each, shuffled, repeated, and
       keeps the robot inside the tracked area. sim:=true stands the simulated
       robot in for radio, mocap and robot; with sim:=false the radio and mocap
       nodelets must be publishing/consuming cmd and pose in the namespace. -->
  <arg name="sim" default="true"/>
  <arg name="robot" default="prismbot" doc="namespace of the robot's topics"/>
  <arg name="bag" default="$(env HOME)/.ros/prismbot_collect.bag" doc="bag to record"/>
  <arg name="record" default="true"/>
  <arg name="repeats" default="20"/>
  <arg name="levels" default="[0, 10000, 20000, 30000]"/>
  <arg name="seed" default="1"/>
  <arg name="plant_file" default="$(find prismbot)/config/plant_default.yaml"/>
  <arg name="exit_when_done" default="true" doc="end the launch when the schedule is complete"/>
  <arg name="speedup" default="5" doc="sim only: sim seconds per wall second (more makes the step timing jitter)"/>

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
    <include file="$(find prismbot)/launch/include/collector.launch">
      <arg name="repeats" value="$(arg repeats)"/>
      <arg name="levels" value="$(arg levels)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="exit_when_done" value="$(arg exit_when_done)"/>
      <arg name="min_subscribers" value="$(eval 1 if record else 0)"/>
    </include>
    <node if="$(arg record)" pkg="rosbag" type="record" name="record" output="log"
          args="-O $(arg bag) /$(arg robot)/cmd /$(arg robot)/pose /$(arg robot)/excitation /tf"/>
  </group>
</launch>
