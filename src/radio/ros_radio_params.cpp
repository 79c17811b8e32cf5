#include "prismbot/radio/ros_radio_params.h"

#include "prismbot/common/home_dir.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/common/ros_robot.h"

namespace prismbot {
namespace radio {

RadioNodeletParams readRadioParams(const ros::NodeHandle& pnh, bool warn_unknown) {
  const ros_util::ParamReader p(pnh, radioParamTable());
  if (warn_unknown) {
    for (const std::string& w : p.unknown()) ROS_WARN_STREAM("radio: " << w);
  }
  RadioNodeletParams c;
  c.uri = p.text("uri");
  RadioUri uri;
  try {
    uri = parseRadioUri(c.uri);
  } catch (const std::invalid_argument& e) {
    p.fail("uri", e.what());
  }
  c.dongle.index = uri.dongle_index;
  c.dongle.serial = p.text("dongle_serial");
  RobotLinkConfig& l = c.link;
  l.radio = uri.settings;
  ros_util::refuseRenamedRobotParameter(pnh);
  c.robot = p.text("robot_file");
  const RobotDescription robot = ros_util::loadRobot(pnh.resolveName("robot_file"), c.robot);
  l.outputs.clear();
  for (const MotorPlacement& m : robot.motors) l.outputs.push_back(m.output);
  const std::string firmware = p.text("firmware");
  if (firmware.empty()) {
    l.firmware = robot.firmware;
  } else if (firmware == "prism") {
    l.firmware = Firmware::Prism;
  } else if (firmware == "stock") {
    l.firmware = Firmware::Stock;
  } else {
    p.fail("firmware", "'" + firmware + "' is not '' (the robot file's), 'prism' or 'stock'");
  }
  const int dbm = p.whole("power_dbm");
  if (dbm != -18 && dbm != -12 && dbm != -6 && dbm != 0) {
    p.fail("power_dbm",
           "the Crazyradio PA sends at -18, -12, -6 or 0 dBm, not " + std::to_string(dbm));
  }
  l.radio.power = (dbm + 18) / 6;
  l.radio.retries = p.whole("retries");
  l.radio.ack_payload_bytes = p.whole("ack_payload_bytes");
  l.command_timeout_s = p.number("command_timeout");
  l.max_pwm = static_cast<std::uint16_t>(p.whole("max_pwm"));
  l.window = p.whole("link_window");
  l.warn_ack_ratio = p.number("warn_ack_ratio");
  l.error_ack_ratio = p.number("error_ack_ratio");
  l.no_ack_error_s = p.number("no_ack_error");
  c.send_rate = p.number("send_rate");
  c.send_on_change = p.flag("send_on_change");
  c.stop_tries = p.whole("stop_tries");
  c.wait_for_dongle = p.flag("wait_for_dongle");
  c.publish_link = p.flag("publish_link");
  c.diagnostics_period = p.number("diagnostics_period");
  c.master_check_period = p.number("master_check_period");
  c.logging = p.flag("logging");
  l.log_polls = p.whole("log_polls");
  c.toc_cache = p.text("toc_cache");
  if (c.toc_cache.empty()) c.toc_cache = rosHomeDir("toc");
  c.frame_id = p.text("frame_id");
  if (c.logging) {
    for (const LogBlockDescription& b : robot.logging) {
      l.logging.blocks.push_back({b.name, b.period_ms, b.variables});
    }
    l.logging.toc_cache_dir = c.toc_cache;
  }
  l.log_budget_s = 0.4 / c.send_rate;  // logging's share of a tick
  if (1.0 / c.send_rate > 0.5 * l.command_timeout_s) {
    p.fail("send_rate", "must send at least twice per command_timeout");
  }
  try {
    validate(l);
  } catch (const std::invalid_argument& e) {
    throw ros_util::ParameterError("parameter " + pnh.getNamespace() + ": " + e.what());
  }
  return c;
}

}  // namespace radio
}  // namespace prismbot
