<launch>
  <!-- Two robots, two addresses, one Crazyradio: both radio nodelets in one
       manager share the dongle (started under umockdev-run by the checker). -->
  <node pkg="nodelet" type="nodelet" name="radios" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="radio" ns="emu1" output="screen"
        args="load prismbot/Radio /radios">
    <param name="uri" value="radio://0/80/2M/E7E7E7E7E7"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="radio" ns="emu2" output="screen"
        args="load prismbot/Radio /radios">
    <param name="uri" value="radio://0/80/2M/E7E7E7E7E8"/>
  </node>
</launch>
