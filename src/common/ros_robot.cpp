#include "prismbot/common/ros_robot.h"

#include <ros/package.h>

#include "prismbot/common/ros_params.h"
#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace ros_util {

RobotDescription loadRobot(const std::string& param_name, const std::string& robot) {
  std::string file = robot;
  if (file.empty()) {
    // Once a process: getPath runs rospack (tens of ms on a loaded machine,
    // paid by every robot a manager loads before its zeros reach the next).
    static const std::string package = ros::package::getPath("prismbot");
    if (package.empty()) {
      throw ParameterError("parameter " + param_name +
                           " is empty (the thesis robot) but the prismbot package is not on "
                           "ROS_PACKAGE_PATH: name a robot file");
    }
    file = package + "/config/robots/prism_thesis.yaml";
  }
  try {
    return loadRobotDescription(file);
  } catch (const YamlError& e) {
    throw ParameterError("parameter " + param_name + ": " + e.what());
  }
}

void refuseRenamedRobotParameter(const ros::NodeHandle& pnh) {
  if (pnh.hasParam("robot")) {
    throw ParameterError("parameter " + pnh.resolveName("robot") + " is now " +
                         pnh.resolveName("robot_file") +
                         " (the robot description file; `robot` in the launch files is the "
                         "robot's namespace)");
  }
}

}  // namespace ros_util
}  // namespace prismbot
