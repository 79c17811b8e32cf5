#include "prismbot/mocap/mocap_params.h"

#include <cmath>

namespace prismbot {
namespace mocap {

const ParamTable& mocapParamTable() {
  static const MocapParams d;
  static const NatNetClientConfig& n = d.natnet;
  static const VrpnClientConfig& v = d.vrpn;
  static const ParamTable table(
      "prismbot/Mocap",
      {
          {"stream", d.stream},
          {"server", n.server},
          {"local_address", n.local_address},
          {"bodies_file", d.bodies_file},
          {"rigid_body", d.rigid_body},
          {"yaw_offset", d.yaw_offset, -M_PI, M_PI},
          {"up_axis", std::string(d.y_up ? "y" : "z")},
          {"world_frame", d.world_frame},
          {"publish_tf", d.publish_tf},
          {"connection", std::string(n.multicast ? "multicast" : "unicast")},
          {"command_port", int{n.command_port}, 1, 65535},
          {"data_port", int{n.data_port}, 1, 65535},
          {"multicast_group", n.multicast_group},
          {"natnet_version", n.version},
          {"keepalive_period", n.keepalive_s, 0.05, 60},
          {"vrpn_port", int{v.port}, 1, 65535},
          {"vrpn_connection", std::string(v.udp_callback ? "udp_callback" : "tcp")},
          {"vrpn_clock", std::string(v.use_server_clock ? "server" : "mapped")},
          {"reconnect_period", v.retry_s, 0.05, 60},
          {"stale_after", d.stale_after, 0.01, 60},
          {"diagnostics_period", d.diagnostics_period, 0.1, 60},
      });
  return table;
}

}  // namespace mocap
}  // namespace prismbot
