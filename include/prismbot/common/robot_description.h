// A robot description (config/robots/*.yaml, format prismbot-robot/1): a Prism
// bot's motors in command order, the Crazyflie output each is wired to, the
// firmware that drives them and the learned PWM range. Every part that needs a
// motor count reads it from here; the Python side reads the same file
// (src/prismbot/bags/robot_description.py) with the same rules.
#pragma once

#include <string>
#include <vector>

#include "prismbot/common/motor_pwm.h"

namespace prismbot {

enum class RobotFirmware {
  Prism,  // the Prism bot fork: one packet carries 2 motors (M4 and M1)
  Stock,  // stock Crazyflie firmware: motorPowerSet, any of M1-M4
};

struct MotorPlacement {
  std::string name;               // "left", "front", ...
  int output = 1;                 // the Crazyflie motor output it is wired to: 1..4 for M1..M4
  double x = 0, y = 0;            // m, position in the body frame (x forward, y left)
  double axis_x = 0, axis_y = 1;  // the mass's spin axis in the body's plane
  std::string like;               // the thesis motor it is built like: left or right
};

// A block of the robot's own senses to stream over CRTP logging: variables
// by their firmware names (group.name), one packet every period_ms.
struct LogBlockDescription {
  std::string name;
  int period_ms = 10;
  std::vector<std::string> variables;
};
// Without a `logging:` key: the IMU (gyro.x/y/z in deg/s, acc.x/y/z in g)
// every 10 ms and the battery (pm.vbat, V) every 100 ms. `logging: []`: none.
std::vector<LogBlockDescription> defaultLogBlocks();

struct RobotDescription {
  std::string file;  // where it was read from
  std::string name;
  RobotFirmware firmware = RobotFirmware::Prism;
  unsigned pwm_max = 30000;  // the learned range's top
  std::vector<MotorPlacement> motors;
  std::vector<LogBlockDescription> logging = defaultLogBlocks();

  int motorCount() const { return static_cast<int>(motors.size()); }
  // The motor driven by output M<output>, or -1 when none is.
  int motorOnOutput(int output) const;
};

// Throws YamlError naming the file and the field.
RobotDescription loadRobotDescription(const std::string& file);

}  // namespace prismbot
