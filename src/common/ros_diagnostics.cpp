#include "prismbot/common/ros_diagnostics.h"

#include <cstdio>

namespace prismbot {
namespace ros_util {

DiagnosticsTask::DiagnosticsTask(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                                 const std::string& nodelet_name, const std::string& task,
                                 const std::string& hardware_id, double period, Fill fill,
                                 Clock clock)
    : updater_(nh, pnh, nodelet_name) {
  updater_.setHardwareID(hardware_id);
  updater_.add(task, std::move(fill));
  // force_update: our own period (each nodelet's diagnostics_period), not the
  // updater's ~diagnostic_period.
  if (clock == Clock::wall) {
    wall_timer_ = nh.createWallTimer(
        ros::WallDuration(period), [this](const ros::WallTimerEvent&) { updater_.force_update(); });
  } else {
    timer_ = nh.createTimer(ros::Duration(period),
                            [this](const ros::TimerEvent&) { updater_.force_update(); });
  }
}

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
