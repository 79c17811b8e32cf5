<launch>
  <!-- The Crazyradio driver (leaf), its own process in the current namespace:
       radio_node, respawned at once when it dies (a fresh driver sends zeros
       the moment the dongle opens, so a killed driver stops the robot without
       waiting for the firmware's 2 s watchdog). Takes cmd, publishes
       radio_link and /diagnostics. Every parameter and its default is in
       config/radio.yaml (params_file); an arg left empty keeps the file's value.
       Several robots on one dongle share it inside one nodelet manager instead
       (prismbot/Radio; test/rostest/two_radios.launch). -->
  <arg name="params_file" default="$(find prismbot)/config/radio.yaml" doc="the parameters"/>
  <arg name="robot_file" default="" doc="the robot description, config/robots/*.yaml (empty: the thesis robot)"/>
  <arg name="uri" default="" doc="radio://index/channel/rate[/address]"/>
  <arg name="dongle_serial" default="" doc="pick the dongle by USB serial instead of index"/>
  <arg name="firmware" default="" doc="prism (has a watchdog) or stock (NO watchdog)"/>
  <arg name="send_rate" default="" doc="packets per second, Hz"/>
  <arg name="command_timeout" default="" doc="s without cmd before zeros are sent"/>
  <arg name="power_dbm" default="" doc="-18, -12, -6 or 0"/>
  <arg name="wait_for_dongle" default="" doc="retry a missing dongle instead of failing"/>

  <node pkg="prismbot" type="radio_node" name="radio" output="screen" respawn="true"
        respawn_delay="0">
    <rosparam command="load" file="$(arg params_file)"/>
    <param if="$(eval robot_file != '')" name="robot_file" value="$(arg robot_file)"/>
    <param if="$(eval uri != '')" name="uri" value="$(arg uri)"/>
    <param if="$(eval dongle_serial != '')" name="dongle_serial" type="str" value="$(arg dongle_serial)"/>
    <param if="$(eval firmware != '')" name="firmware" value="$(arg firmware)"/>
    <param if="$(eval send_rate != '')" name="send_rate" value="$(arg send_rate)"/>
    <param if="$(eval command_timeout != '')" name="command_timeout" value="$(arg command_timeout)"/>
    <param if="$(eval power_dbm != '')" name="power_dbm" value="$(arg power_dbm)"/>
    <param if="$(eval wait_for_dongle != '')" name="wait_for_dongle" value="$(arg wait_for_dongle)"/>
  </node>
</launch>
