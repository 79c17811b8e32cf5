// The files a program keeps for later runs (the solved plants, the robots'
// TOCs): under $ROS_HOME/prismbot, or ~/.ros/prismbot without it, as ROS
// keeps its own.
#pragma once

#include <string>

namespace prismbot {

// $ROS_HOME/prismbot/<sub> (else $HOME/.ros/prismbot/<sub>); "" when neither is set.
std::string rosHomeDir(const std::string& sub);
// Creates `dir` and its parents (mode 0755); false when one cannot be made.
bool makeDirs(const std::string& dir);

}  // namespace prismbot
