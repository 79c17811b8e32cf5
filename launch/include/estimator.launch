<launch>
  <!-- The pose estimator nodelet (leaf). Loads into `manager` in the current
       namespace; takes pose, imu and cmd, publishes pose_estimate. Every
       parameter and its default is in config/estimator.yaml (params_file);
       an arg left empty keeps the file's value. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="params_file" default="$(find prismbot)/config/estimator.yaml" doc="the parameters"/>
  <arg name="model_file" default="$(find prismbot)/config/models/main_job_gaussian_table.yaml"
       doc="the learned model whose step for each command is the motion between poses"/>
  <arg name="robot_file" default="" doc="the robot description (empty: the thesis robot)"/>
  <arg name="use_gyro" default="" doc="take the yaw rate from imu"/>

  <node pkg="nodelet" type="nodelet" name="estimator" args="load prismbot/Estimator $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param name="model_file" value="$(arg model_file)"/>
    <param if="$(eval robot_file != '')" name="robot_file" value="$(arg robot_file)"/>
    <param if="$(eval use_gyro != '')" name="use_gyro" value="$(arg use_gyro)"/>
  </node>
</launch>
