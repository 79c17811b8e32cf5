<launch>
  <!-- Three simulated Prism bots side by side, each in its own namespace with
       its own nodelet manager, plant seed and path, shown in one rviz: robot1
       on the figure-8, robot2 on the rounded square, robot3 on the lopsided
       figure-8. On wall time (several simulators cannot share one /clock). -->
  <arg name="controller" default="diff_drive" doc="strategy of all three: diff_drive or mdp"/>
  <arg name="model_file" default="$(find prismbot)/config/models/recovered_table_5_1_gaussian_table.yaml"/>
  <arg name="rviz" default="true"/>

  <param name="/use_sim_time" value="false"/>
  <group ns="robot1">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/sim_bot.launch">
      <arg name="seed" value="1"/>
      <arg name="speedup" value="1"/>
      <arg name="publish_clock" value="false"/>
      <arg name="start_x" value="-0.45"/>
      <arg name="start_yaw" value="1.5708"/>
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="controller" value="$(arg controller)"/>
      <arg name="model_file" value="$(arg model_file)"/>
      <arg name="path_offset" value="[-0.75, 0.0]"/>
    </include>
  </group>
  <group ns="robot2">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/sim_bot.launch">
      <arg name="seed" value="2"/>
      <arg name="speedup" value="1"/>
      <arg name="publish_clock" value="false"/>
      <arg name="start_x" value="0.25"/>
      <arg name="start_y" value="0.17"/>
      <arg name="start_yaw" value="1.5708"/>
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="controller" value="$(arg controller)"/>
      <arg name="model_file" value="$(arg model_file)"/>
      <arg name="path_file" value="$(find prismbot)/config/paths/rounded_square.csv"/>
    </include>
  </group>
  <group ns="robot3">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/sim_bot.launch">
      <arg name="seed" value="3"/>
      <arg name="speedup" value="1"/>
      <arg name="publish_clock" value="false"/>
      <arg name="start_x" value="1.05"/>
      <arg name="start_yaw" value="1.5708"/>
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="controller" value="$(arg controller)"/>
      <arg name="model_file" value="$(arg model_file)"/>
      <arg name="path_file" value="$(find prismbot)/config/paths/lopsided_figure8.csv"/>
      <arg name="path_offset" value="[0.75, 0.0]"/>
    </include>
  </group>
  <include if="$(arg rviz)" file="$(find prismbot)/launch/include/rviz.launch">
    <arg name="config" value="$(find prismbot)/config/multi_robot.rviz"/>
  </include>
</launch>
