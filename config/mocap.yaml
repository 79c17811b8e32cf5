# Parameters of the OptiTrack listener (prismbot/Mocap, mocap_node). Read once
# at start; a bad value stops the nodelet with the parameter's name.

# natnet: Motive's own stream (lowest latency, exposure timestamps).
# vrpn:   Motive's VRPN server (what the thesis used).
stream: natnet
# Motive's PC (IPv4). NatNet: "" finds it by a broadcast discovery.
server: 127.0.0.1
# This PC's address on the mocap network (the interface to use); "" = any.
local_address: ""
# Rigid bodies -> robot namespaces (a YAML file; mocap.launch passes
# config/mocap_bodies.yaml). Without it, rigid_body names the one rigid body
# whose pose goes to this nodelet's namespace (hardware.launch does that).
bodies_file: ""
rigid_body: ""
# rad: with rigid_body, the body's x axis less the robot's forward, removed
# from every pose (scripts/calibrate_body measures it; a bodies_file gives
# each body its own yaw_offset).
yaw_offset: 0.0
# Motive streams Y-up by default ("y": converted to Z-up, REP 103); "z" when
# Motive's streaming up axis is set to Z.
up_axis: y
world_frame: world
publish_tf: true

# --- NatNet ---------------------------------------------------------------
# multicast: frames to the group on data_port (Motive's default);
# unicast: frames to this client, kept alive every keepalive_period s.
connection: multicast
command_port: 1510
data_port: 1511
multicast_group: 239.255.42.99
# "" = the version the server reports (NAT_SERVERINFO); else e.g. "3.1", "4.1".
natnet_version: ""
keepalive_period: 1.0

# --- VRPN -----------------------------------------------------------------
vrpn_port: 3883
# tcp: connect to server:vrpn_port; udp_callback: ask the server to connect
# back to local_address ("": the address of the interface that routes to the
# server), how the stock VRPN client connects.
vrpn_connection: tcp
# server: stamp poses with the server's message time (keep Motive's PC on
# NTP/chrony); mapped: map it onto this PC's clock by the least-delay offset.
vrpn_clock: server
# s between reconnect attempts when the VRPN server is gone.
reconnect_period: 1.0

# --- diagnostics ----------------------------------------------------------
# A robot without a pose for this long is a WARN (the controller stops its
# motors on its own stale_timeout).
stale_after: 0.5
diagnostics_period: 1.0
