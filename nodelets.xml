<class_libraries>
  <library path="lib/libprismbot_sim_nodelet">
    <class name="prismbot/SimBot" type="prismbot::sim::SimBotNodelet"
           base_class_type="nodelet::Nodelet">
      <description>
        Simulated Prism bot: takes cmd, publishes pose and TF like motion
        capture would, and drives /clock (sim time).
      </description>
    </class>
  </library>
  <library path="lib/libprismbot_fleet_sim_nodelet">
    <class name="prismbot/FleetSim" type="prismbot::sim::FleetSimNodelet"
           base_class_type="nodelet::Nodelet">
      <description>
        A simulated fleet: every robot of a fleet file on one clock, each its
        own plant, taking its cmd and publishing its pose and TF; reports
        contacts between the robots' footprints.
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
  <library path="lib/libprismbot_collector_nodelet">
    <class name="prismbot/Collector" type="prismbot::collect::CollectorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>
        System-identification collector: every PWM pair of a grid held for one
        step in a shuffled order, keeping the robot inside the tracked area.
      </description>
    </class>
  </library>
  <library path="lib/libprismbot_radio_nodelet">
    <class name="prismbot/Radio" type="prismbot::radio::RadioNodelet"
           base_class_type="nodelet::Nodelet">
      <description>
        Crazyradio PA driver: takes cmd, sends the Prism bot motor packet at a
        steady rate, zeros when cmd stops and on every way out; link quality
        on /diagnostics and radio_link.
      </description>
    </class>
  </library>
  <library path="lib/libprismbot_mocap_nodelet">
    <class name="prismbot/Mocap" type="prismbot::mocap::MocapNodelet"
           base_class_type="nodelet::Nodelet">
      <description>
        OptiTrack listener: NatNet (2.5 to 4.1+) or VRPN from Motive; each
        robot's pose and TF, Z-up, stamped at the measurement.
      </description>
    </class>
  </library>
  <library path="lib/libprismbot_estimator_nodelet">
    <class name="prismbot/Estimator" type="prismbot::estimation::EstimatorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>
        The robot's pose now: motion capture (at its exposure stamps), the
        gyro's yaw rate and the learned model's step for the command fused,
        latency compensated and predicted through occlusions, with its
        covariance, on pose_estimate.
      </description>
    </class>
  </library>
</class_libraries>
