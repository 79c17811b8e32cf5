// The radio driver's parameters (prismbot/Radio): the structs' initialisers
// are the defaults, the table names them for rosparam, and config/radio.yaml
// documents them (checked against the table by a test).
#pragma once

#include <string>

#include "prismbot/common/param_table.h"
#include "prismbot/radio/robot_link.h"
#include "prismbot/radio/usb_transport.h"

namespace prismbot {
namespace radio {

struct RadioNodeletParams {
  std::string uri = "radio://0/80/2M/E7E7E7E7E7";
  DongleSelector dongle;
  RobotLinkConfig link;    // its outputs (and firmware, unless overridden) from the robot file
  std::string robot;       // the robot file ("": the thesis robot, config/robots/prism_thesis.yaml)
  std::string firmware;    // "": the robot file's; prism or stock: that firmware, whatever it says
  double send_rate = 100;  // Hz
  // A changed command goes out at once, the send grid restarting from it;
  // false: at the next send of the grid (up to 1/send_rate later).
  bool send_on_change = true;
  int stop_tries = 5;  // zero packets on the way out until one is acked
  bool wait_for_dongle = true;
  bool publish_link = true;
  double diagnostics_period = 1.0;   // s
  double master_check_period = 0.1;  // s between checks that the ROS master answers; 0: none
  bool logging = true;               // stream the robot file's log blocks (its IMU and battery)
  std::string toc_cache;             // "": $ROS_HOME/prismbot/toc (~/.ros/prismbot/toc)
  std::string frame_id;              // of imu, battery, log; "": <robot name>/base_link
};

const ParamTable& radioParamTable();

}  // namespace radio
}  // namespace prismbot
