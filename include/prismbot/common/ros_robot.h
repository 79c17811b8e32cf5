// The robot description a nodelet drives, from its private `robot_file` parameter:
// a robot file's path, or "" for the thesis robot (the package's
// config/robots/prism_thesis.yaml, the one default).
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "prismbot/common/robot_description.h"

namespace prismbot {
namespace ros_util {

// The file `robot` names ("" the thesis robot's). Throws ParameterError
// naming the parameter and what is wrong with the file.
RobotDescription loadRobot(const std::string& param_name, const std::string& robot);
// The parameter was `robot` until 2026-12-23 (the launch files' `robot` arg is
// the namespace): one still set stops the nodelet, naming the new name, rather
// than being ignored and the thesis robot driven in its place.
void refuseRenamedRobotParameter(const ros::NodeHandle& pnh);

}  // namespace ros_util
}  // namespace prismbot
