#include "prismbot/radio/zeros_first.h"

#include <algorithm>

#include "prismbot/radio/robot_link.h"
#include "prismbot/radio/ros_radio_params.h"
#include "prismbot/radio/usb_transport.h"

namespace prismbot {
namespace radio {

ZerosSent sendZerosFirst(const std::vector<std::string>& radio_nodelets, const Logger& log) {
  ZerosSent sent;
  for (const std::string& name : radio_nodelets) {
    RadioNodeletParams params;
    try {
      params = readRadioParams(ros::NodeHandle(name), false);
    } catch (const std::exception& e) {
      ++sent.skipped;
      logTo(log, LogLevel::Warn, "zeros first: " + name + " skipped (" + e.what() + ")");
      continue;
    }
    std::shared_ptr<SharedDongle> dongle = DongleHub::get(params.dongle, libusbOpener(log), log);
    if (std::find(sent.dongles.begin(), sent.dongles.end(), dongle) == sent.dongles.end()) {
      sent.dongles.push_back(dongle);
    }
    // One try: the zeros reach every robot before any robot's second try.
    // The nodelet, once loaded, sends zeros at its rate until a command comes.
    RobotLink link(params.link, dongle, log);
    ++sent.robots;
    if (link.stopMotors(SteadyClock::now(), 1)) ++sent.acked;
  }
  return sent;
}

}  // namespace radio
}  // namespace prismbot
