// The one place a PWM pair becomes a MotorCommand message: the controller,
// the collector and the offline collection all send what this builds.
#pragma once

#include <ros/time.h>

#include <cstdint>

#include "prismbot/MotorCommand.h"
#include "prismbot/common/pose2d.h"

namespace prismbot {
namespace ros_util {

inline MotorCommand motorCommand(const MotorPwm& pwm, const ros::Time& stamp) {
  MotorCommand cmd;
  cmd.header.stamp = stamp;
  cmd.left = static_cast<std::uint16_t>(pwm.left);
  cmd.right = static_cast<std::uint16_t>(pwm.right);
  return cmd;
}

}  // namespace ros_util
}  // namespace prismbot
