<launch>
  <!-- Three simulated Prism bots of different morphologies side by side on
       the figure-8, each driven by the MDP on the model of its own collection,
       in one rviz: robot1 the thesis robot (its two motors on either side),
       robot2 two motors staggered on one side (it travels 55 degrees off its
       body axis, so it starts turned by that), robot3 four motors. One
       command per 0.5 s step (the thesis' regime), with the parameter files
       for any robot. On wall time (several simulators cannot share one /clock). -->
  <arg name="rviz" default="true"/>
  <param name="/use_sim_time" value="false"/>
  <group ns="thesis">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/sim_bot.launch">
      <arg name="seed" value="1"/>
      <arg name="speedup" value="1"/>
      <arg name="publish_clock" value="false"/>
      <arg name="start_x" value="-0.45"/>
      <arg name="start_yaw" value="1.5708"/>
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="controller" value="mdp"/>
      <arg name="params_file" value="$(find prismbot)/config/mdp_step_any_robot.yaml"/>
      <arg name="model_file" value="$(find prismbot)/config/models/main_job_gaussian_table.yaml"/>
      <arg name="command_period" value="0.5"/>
      <arg name="path_offset" value="[-0.75, 0.0]"/>
    </include>
  </group>
  <group ns="staggered">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/sim_bot.launch">
      <arg name="plant_file" value="$(find prismbot)/config/plant_staggered.yaml"/>
      <arg name="seed" value="2"/>
      <arg name="speedup" value="1"/>
      <arg name="publish_clock" value="false"/>
      <arg name="start_x" value="0.3"/>
      <arg name="start_yaw" value="0.607"/>  <!-- pi/2 less its travel direction, 0.964 rad -->
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="controller" value="mdp"/>
      <arg name="robot_file" value="$(find prismbot)/config/robots/prism_staggered.yaml"/>
      <arg name="params_file" value="$(find prismbot)/config/mdp_step_any_robot.yaml"/>
      <arg name="model_file" value="$(find prismbot)/config/models/prism_staggered_gaussian_table.yaml"/>
      <arg name="command_period" value="0.5"/>
    </include>
  </group>
  <group ns="four">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>
    <include file="$(find prismbot)/launch/include/sim_bot.launch">
      <arg name="plant_file" value="$(find prismbot)/config/plant_four.yaml"/>
      <arg name="seed" value="3"/>
      <arg name="speedup" value="1"/>
      <arg name="publish_clock" value="false"/>
      <arg name="start_x" value="1.05"/>
      <arg name="start_yaw" value="1.678"/>  <!-- pi/2 less its travel direction, -0.107 rad -->
    </include>
    <include file="$(find prismbot)/launch/include/controller.launch">
      <arg name="controller" value="mdp"/>
      <arg name="robot_file" value="$(find prismbot)/config/robots/prism_four.yaml"/>
      <arg name="params_file" value="$(find prismbot)/config/mdp_step_many_motors.yaml"/>
      <arg name="model_file" value="$(find prismbot)/config/models/prism_four_mlp.yaml"/>
      <arg name="command_period" value="0.5"/>
      <arg name="path_offset" value="[0.75, 0.0]"/>
    </include>
  </group>
  <include if="$(arg rviz)" file="$(find prismbot)/launch/include/rviz.launch">
    <arg name="config" value="$(find prismbot)/config/morphologies.rviz"/>
  </include>
</launch>
