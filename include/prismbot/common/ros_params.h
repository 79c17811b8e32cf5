// Reading a nodelet's parameters once, in onInit, into a plain struct: every
// value is checked and a bad one throws with the parameter's full name and why.
#pragma once

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/common/logging.h"

namespace prismbot {
namespace ros_util {

class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

  double getDouble(const std::string& name, double fallback, double min, double max) const;
  int getInt(const std::string& name, int fallback, int min, int max) const;
  bool getBool(const std::string& name, bool fallback) const;
  // A list of numbers, each in [min, max].
  std::vector<double> getDoubles(const std::string& name, const std::vector<double>& fallback,
                                 double min, double max) const;
  std::string getString(const std::string& name, const std::string& fallback) const;
  std::string requireString(const std::string& name) const;

  [[noreturn]] void fail(const std::string& name, const std::string& why) const;

 private:
  ros::NodeHandle nh_;
};

// The namespace's last component ("/lab/prismbot" -> "prismbot"), for frame names.
std::string robotNameFromNamespace(const std::string& ns);

// Forwards a core's log lines to rosconsole under the given logger name.
Logger rosLogger(const std::string& name);

}  // namespace ros_util
}  // namespace prismbot
