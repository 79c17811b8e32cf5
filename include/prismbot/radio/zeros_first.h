// Zeros first: a radio manager that starts (fresh, or respawned after a crash)
// sends every robot it will drive a zero motor packet before it loads
// anything, so no robot waits for the nodelets loaded before its own to hear
// that its motors stop (each nodelet's load costs its parameters, its robot
// file, its topics and, with logging, its log blocks).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "prismbot/common/logging.h"
#include "prismbot/radio/shared_dongle.h"

namespace prismbot {
namespace radio {

struct ZerosSent {
  int robots = 0;   // zeros went out to this many
  int acked = 0;    // of which acknowledged
  int skipped = 0;  // parameters unreadable: the robot's own nodelet will say why
  // Held until the nodelets are loaded: the dongles stay open for them
  // (DongleHub shares a dongle only while someone holds it).
  std::vector<std::shared_ptr<SharedDongle>> dongles;
};

// One zero packet (with the dongle's retries) to each radio nodelet's robot,
// named by the nodelet's resolved name (its private parameters).
ZerosSent sendZerosFirst(const std::vector<std::string>& radio_nodelets, const Logger& log);

}  // namespace radio
}  // namespace prismbot
