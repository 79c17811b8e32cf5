// Key/value lines of a /diagnostics status, with numbers formatted once.
#pragma once

#include <diagnostic_msgs/DiagnosticStatus.h>

#include <string>

namespace prismbot {
namespace ros_util {

void addValue(diagnostic_msgs::DiagnosticStatus& status, const std::string& key,
              const std::string& value);
// printf-style formatting of one number, e.g. formatNumber(1.5, "%.3f").
std::string formatNumber(double value, const char* format);

}  // namespace ros_util
}  // namespace prismbot
