#include "prismbot/radio/radio_params.h"

namespace prismbot {
namespace radio {

const ParamTable& radioParamTable() {
  static const RadioNodeletParams d;
  static const RobotLinkConfig& l = d.link;
  static const ParamTable table(
      "prismbot/Radio",
      {
          {"uri", d.uri},
          {"dongle_serial", d.dongle.serial},
          {"robot_file", d.robot},
          {"firmware", d.firmware},
          {"send_rate", d.send_rate, 10, 1000},
          {"send_on_change", d.send_on_change},
          {"command_timeout", l.command_timeout_s, 0.01, 1.0},
          {"max_pwm", int{l.max_pwm}, 1000, 60000},
          {"power_dbm", l.radio.power * 6 - 18, -18, 0},  // power index 0..3 = -18..0 dBm
          {"retries", l.radio.retries, 0, 15},
          {"ack_payload_bytes", l.radio.ack_payload_bytes, 0, 32},
          {"stop_tries", d.stop_tries, 1, 100},
          {"wait_for_dongle", d.wait_for_dongle},
          {"publish_link", d.publish_link},
          {"link_window", l.window, 1, 100000},
          {"warn_ack_ratio", l.warn_ack_ratio, 0, 1},
          {"error_ack_ratio", l.error_ack_ratio, 0, 1},
          {"no_ack_error", l.no_ack_error_s, 0.01, 60},
          {"diagnostics_period", d.diagnostics_period, 0.1, 60},
          {"master_check_period", d.master_check_period, 0, 10},
          {"logging", d.logging},
          {"log_polls", l.log_polls, 0, 8},
          {"toc_cache", d.toc_cache},
          {"frame_id", d.frame_id},
      });
  return table;
}

}  // namespace radio
}  // namespace prismbot
