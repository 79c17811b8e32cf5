<library path="lib/libprismbot_sim_nodelet">
  <class name="prismbot/SimBot" type="prismbot::sim::SimBotNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Simulated Prism bot: takes cmd, publishes pose and TF like motion
      capture would, and drives /clock (sim time).
    </description>
  </class>
</library>
<library path="lib/libprismbot_controller_nodelet">
  <class name="prismbot/Controller" type="prismbot::control::ControllerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Path-following controller: takes pose, publishes cmd, tracking,
      reference_path and trail. Strategy chosen by parameter.
    </description>
  </class>
</library>
