// The robot description a nodelet drives, from its private `robot` parameter:
// a robot file's path, or "" for the thesis robot (the package's
// config/robots/prism_thesis.yaml, the one default).
#pragma once

#include <string>

#include "prismbot/common/robot_description.h"

namespace prismbot {
namespace ros_util {

// The file `robot` names ("" the thesis robot's). Throws ParameterError
// naming the parameter and what is wrong with the file.
RobotDescription loadRobot(const std::string& param_name, const std::string& robot);

}  // namespace ros_util
}  // namespace prismbot
