<launch>
  <!-- The Crazyradio driver nodelet (leaf). Loads into `manager` in the current
       namespace; takes cmd, publishes radio_link and /diagnostics. Every
       parameter and its default is in config/radio.yaml (params_file); an arg
       left empty keeps the file's value. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="params_file" default="$(find prismbot)/config/radio.yaml" doc="the parameters"/>
  <arg name="uri" default="" doc="radio://index/channel/rate[/address]"/>
  <arg name="dongle_serial" default="" doc="pick the dongle by USB serial instead of index"/>
  <arg name="firmware" default="" doc="prism (has a watchdog) or stock (NO watchdog)"/>
  <arg name="send_rate" default="" doc="packets per second, Hz"/>
  <arg name="command_timeout" default="" doc="s without cmd before zeros are sent"/>
  <arg name="power_dbm" default="" doc="-18, -12, -6 or 0"/>
  <arg name="wait_for_dongle" default="" doc="retry a missing dongle instead of failing"/>

  <node pkg="nodelet" type="nodelet" name="radio" args="load prismbot/Radio $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param if="$(eval uri != '')" name="uri" value="$(arg uri)"/>
    <param if="$(eval dongle_serial != '')" name="dongle_serial" type="str" value="$(arg dongle_serial)"/>
    <param if="$(eval firmware != '')" name="firmware" value="$(arg firmware)"/>
    <param if="$(eval send_rate != '')" name="send_rate" value="$(arg send_rate)"/>
    <param if="$(eval command_timeout != '')" name="command_timeout" value="$(arg command_timeout)"/>
    <param if="$(eval power_dbm != '')" name="power_dbm" value="$(arg power_dbm)"/>
    <param if="$(eval wait_for_dongle != '')" name="wait_for_dongle" value="$(arg wait_for_dongle)"/>
  </node>
</launch>
