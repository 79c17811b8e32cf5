#include "prismbot/common/home_dir.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdlib>

namespace prismbot {

std::string rosHomeDir(const std::string& sub) {
  if (const char* ros_home = std::getenv("ROS_HOME")) {
    return std::string(ros_home) + "/prismbot/" + sub;
  }
  if (const char* home = std::getenv("HOME")) return std::string(home) + "/.ros/prismbot/" + sub;
  return "";
}

bool makeDirs(const std::string& dir) {
  for (std::size_t i = 1; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      const std::string part = dir.substr(0, i);
      if (::mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
    }
  }
  return true;
}

}  // namespace prismbot
