#include "prismbot/common/ros_diagnostics.h"

#include <cstdio>

namespace prismbot {
namespace ros_util {

void addValue(diagnostic_msgs::DiagnosticStatus& status, const std::string& key,
              const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  status.values.push_back(kv);
}

std::string formatNumber(double value, const char* format) {
  char b[64];
  std::snprintf(b, sizeof b, format, value);
  return b;
}

}  // namespace ros_util
}  // namespace prismbot
