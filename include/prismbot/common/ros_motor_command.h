// The one place a MotorPwm becomes a MotorCommand (or another message's pwm
// field) and back: the controller, the collector, the sim and the radio use these.
#pragma once

#include <ros/time.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/MotorCommand.h"
#include "prismbot/common/motor_pwm.h"

namespace prismbot {
namespace ros_util {

inline std::vector<std::uint16_t> pwmField(const MotorPwm& pwm) {
  return std::vector<std::uint16_t>(pwm.begin(), pwm.end());
}

inline MotorCommand motorCommand(const MotorPwm& pwm, const ros::Time& stamp) {
  MotorCommand cmd;
  cmd.header.stamp = stamp;
  cmd.pwm = pwmField(pwm);
  return cmd;
}

// Throws std::invalid_argument when the message carries no robot's command
// (not 2 to 4 values) or not `motors` of them.
template <class Field>
MotorPwm fromPwmField(const Field& field, int motors) {
  if (static_cast<int>(field.size()) != motors) {
    throw std::invalid_argument("a command of " + std::to_string(field.size()) +
                                " PWM values for a robot of " + std::to_string(motors) + " motors");
  }
  MotorPwm pwm = MotorPwm::zeros(motors);
  for (int i = 0; i < motors; ++i) pwm[i] = field[static_cast<std::size_t>(i)];
  return pwm;
}

}  // namespace ros_util
}  // namespace prismbot
