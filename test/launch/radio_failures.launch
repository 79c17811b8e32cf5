<launch>
  <!-- The radio leaf as the hardware launch uses it, in its own namespace, for
       scripts/radio_failures (run under umockdev-run with the emulated dongle). -->
  <group ns="failures">
    <include file="$(find prismbot)/launch/include/radio.launch"/>
  </group>
</launch>
