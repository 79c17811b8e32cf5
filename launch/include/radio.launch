<launch>
  <!-- The Crazyradio driver nodelet (leaf). Loads into `manager` in the current
       namespace; takes cmd, publishes radio_link and /diagnostics. Every
       parameter is documented in config/radio.yaml. -->
  <arg name="manager" default="manager" doc="nodelet manager to load into (in this namespace)"/>
  <arg name="uri" default="radio://0/80/2M/E7E7E7E7E7" doc="radio://index/channel/rate[/address]"/>
  <arg name="dongle_serial" default="" doc="pick the dongle by USB serial instead of index"/>
  <arg name="firmware" default="prism" doc="prism (has a watchdog) or stock (NO watchdog)"/>
  <arg name="send_rate" default="100.0" doc="packets per second, Hz"/>
  <arg name="command_timeout" default="0.2" doc="s without cmd before zeros are sent"/>
  <arg name="power_dbm" default="0" doc="-18, -12, -6 or 0"/>
  <arg name="wait_for_dongle" default="true" doc="retry a missing dongle instead of failing"/>
  <arg name="params_file" default="$(find prismbot)/config/radio.yaml" doc="all other parameters"/>

  <node pkg="nodelet" type="nodelet" name="radio" args="load prismbot/Radio $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg params_file)"/>
    <param name="uri" value="$(arg uri)"/>
    <param name="dongle_serial" value="$(arg dongle_serial)"/>
    <param name="firmware" value="$(arg firmware)"/>
    <param name="send_rate" value="$(arg send_rate)"/>
    <param name="command_timeout" value="$(arg command_timeout)"/>
    <param name="power_dbm" value="$(arg power_dbm)"/>
    <param name="wait_for_dongle" value="$(arg wait_for_dongle)"/>
  </node>
</launch>
