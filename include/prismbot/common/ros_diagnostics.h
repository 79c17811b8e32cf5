// A nodelet's /diagnostics through diagnostic_updater, and key/value lines
// with numbers formatted once.
#pragma once

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <functional>
#include <string>

namespace prismbot {
namespace ros_util {

// One status of a nodelet, "<nodelet name without its leading />: <task>",
// filled by `fill` and published on /diagnostics every `period` s. On a wall
// clock timer where the nodelet must report while sim time stands still (a
// sim waiting in lockstep, a radio or mocap before /clock exists).
class DiagnosticsTask {
  // diagnostic_updater's Updater without its "Node starting up" placeholder
  // (a status with no values, published when a task is added): every status
  // a prismbot nodelet publishes carries its values.
  class Updater : public diagnostic_updater::Updater {
   public:
    using diagnostic_updater::Updater::Updater;

   private:
    void addedTaskCallback(DiagnosticTaskInternal&) override {}
  };

 public:
  using Fill = std::function<void(diagnostic_updater::DiagnosticStatusWrapper&)>;
  enum class Clock { ros, wall };
  DiagnosticsTask(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& nodelet_name,
                  const std::string& task, const std::string& hardware_id, double period, Fill fill,
                  Clock clock);

 private:
  Updater updater_;
  ros::Timer timer_;
  ros::WallTimer wall_timer_;
};

void addValue(diagnostic_msgs::DiagnosticStatus& status, const std::string& key,
              const std::string& value);
// printf-style formatting of one number, e.g. formatNumber(1.5, "%.3f").
std::string formatNumber(double value, const char* format);

}  // namespace ros_util
}  // namespace prismbot
