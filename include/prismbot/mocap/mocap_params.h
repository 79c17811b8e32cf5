// The OptiTrack listener's parameters (prismbot/Mocap): the structs'
// initialisers are the defaults, the table names them for rosparam, and
// config/mocap.yaml documents them (checked against the table by a test).
#pragma once

#include <string>

#include "prismbot/common/param_table.h"
#include "prismbot/mocap/natnet_client.h"
#include "prismbot/mocap/vrpn_client.h"

namespace prismbot {
namespace mocap {

struct MocapParams {
  std::string stream = "natnet";  // natnet | vrpn
  NatNetClientConfig natnet;
  VrpnClientConfig vrpn;
  bool y_up = true;  // Motive's default; false when Motive streams Z-up
  std::string bodies_file;
  std::string rigid_body;   // without bodies_file: the one robot, in this namespace
  double yaw_offset = 0.0;  // rad, rigid_body's (a bodies_file gives each body its own)
  std::string world_frame = "world";
  bool publish_tf = true;
  double stale_after = 0.5;  // s without a pose: WARN for that robot
  double diagnostics_period = 1.0;
};

const ParamTable& mocapParamTable();

}  // namespace mocap
}  // namespace prismbot
