<launch>
  <!-- rviz with the saved prismbot view: reference path, robot, trail, TF. -->
  <arg name="config" default="$(find prismbot)/config/prismbot.rviz"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)" output="log"/>
</launch>
