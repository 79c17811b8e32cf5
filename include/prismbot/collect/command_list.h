// A design's commands, one per line of a text file: the PWM of each motor,
// separated by commas or spaces, in the robot file's order ('#' starts a
// comment). What scripts/active_design writes and the collector sends.
#pragma once

#include <string>
#include <vector>

#include "prismbot/common/motor_pwm.h"

namespace prismbot {
namespace collect {

// Throws std::invalid_argument naming the file and line: not a number, not
// 0..65535, another count of values than the first line's, no commands.
std::vector<MotorPwm> loadCommandList(const std::string& file);

}  // namespace collect
}  // namespace prismbot
