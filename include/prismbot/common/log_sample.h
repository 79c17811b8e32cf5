// One packet of a log block the robot's Crazyflie streams: variables by their
// firmware names, in the firmware's units (gyro.* deg/s, acc.* g, pm.vbat V).
// The radio decodes them from the robot; the simulated robot makes them.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace prismbot {

struct LogSample {
  std::string block;
  std::uint32_t tick_ms = 0;  // the robot's millisecond tick
  double stamp_s = 0;         // host time of that tick (the clock the caller says)
  std::map<std::string, double> values;
};

}  // namespace prismbot
