<launch>
  <!-- The simulated Prism bot following a path: sim + controller in one nodelet
       manager in the robot's namespace, on sim time, and rviz. An arg left empty keeps the default in
       config/<nodelet>.yaml. -->
  <arg name="robot" default="prismbot" doc="robot name: its namespace and frame prefix"/>
  <arg name="controller" default="diff_drive" doc="strategy: diff_drive or mdp"/>
  <arg name="params_file" default="$(find prismbot)/config/$(arg controller).yaml"/>
  <arg name="model_file" default="$(find prismbot)/config/models/recovered_table_5_1_gaussian_table.yaml"
       doc="learned model for mdp (prismbot-model/1)"/>
  <arg name="path_file" default="" doc="path CSV/YAML; empty: the figure-8"/>
  <arg name="plant_file" default="$(find prismbot)/config/plant_default.yaml"/>
  <arg name="seed" default=""/>
  <arg name="speedup" default="10" doc="sim seconds per wall second"/>
  <arg name="command_period" default=""/>
  <arg name="estimator" default="false"
       doc="drive on the pose estimate (motion capture, the simulated gyro and the model fused) rather than the motion capture's pose"/>
  <arg name="estimator_model_file" default="$(find prismbot)/config/models/main_job_gaussian_table.yaml"
       doc="the learned model the estimator predicts each command's motion with"/>
  <arg name="rviz" default="true"/>
  <arg name="laps" default="0" doc="stop everything after this many laps and print the result (0: run on)"/>
  <arg name="record" default="false" doc="record the run with rosbag (cmd, pose, tracking, reference_path, plan, imu, battery, pose_estimate)"/>
  <arg name="bag" default="$(env HOME)/.ros/prismbot_sim.bag" doc="the bag, when record is true"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg robot)">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/sim_bot.launch">
      <arg name="manager" value="manager"/>
      <arg name="plant_file" value="$(arg plant_file)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="speedup" value="$(arg speedup)"/>
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="manager" value="manager"/>
      <arg name="controller" value="$(arg controller)"/>
      <arg name="params_file" value="$(arg params_file)"/>
      <arg name="model_file" value="$(arg model_file)"/>
      <arg name="path_file" value="$(arg path_file)"/>
      <arg name="command_period" value="$(arg command_period)"/>
      <arg name="pose_source" value="$(eval 'estimator' if estimator else '')"/>
    </include>
    <include if="$(arg estimator)" file="$(find prismbot)/launch/include/estimator.launch">
      <arg name="manager" value="manager"/>
      <arg name="model_file" value="$(arg estimator_model_file)"/>
    </include>
    <node if="$(arg record)" pkg="rosbag" type="record" name="record" output="log"
          args="-O $(arg bag) /$(arg robot)/cmd /$(arg robot)/pose /$(arg robot)/tracking /$(arg robot)/reference_path /$(arg robot)/plan /$(arg robot)/imu /$(arg robot)/battery /$(arg robot)/pose_estimate"/>
    <node if="$(eval laps > 0)" pkg="prismbot" type="tracking_monitor" name="tracking_monitor"
          args="--laps $(arg laps)" output="screen" required="true"/>
  </group>
  <include if="$(arg rviz)" file="$(find prismbot)/launch/include/rviz.launch"/>
</launch>
