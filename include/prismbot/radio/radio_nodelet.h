// The radio driver: cmd in, motor packets out through a Crazyradio at a steady
// rate, zeros whenever the command is missing, stale, from before a reconnect,
// and on every way out. The logic is in RobotLink (ROS-free); this nodelet
// reads parameters, runs the send thread and publishes diagnostics.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "prismbot/MotorCommand.h"
#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/common/ros_senses.h"
#include "prismbot/radio/radio_params.h"
#include "prismbot/radio/robot_link.h"

namespace prismbot {
namespace radio {

class RadioNodelet : public nodelet::Nodelet {
 public:
  ~RadioNodelet() override;

 private:
  void onInit() override;
  void onCommand(const MotorCommand::ConstPtr& msg);
  void sendLoop();
  void watchMaster();  // master_check_period: is the ROS master there?
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);

  RadioNodeletParams params_;
  std::shared_ptr<SharedDongle> dongle_;
  std::unique_ptr<RobotLink> link_;
  ros::Subscriber cmd_sub_;
  ros::Publisher link_pub_;
  std::unique_ptr<ros_util::SensePublisher> senses_;  // with logging: imu, battery, log
  std::thread sender_, master_watch_;
  std::atomic<bool> master_ok_{true};
  std::atomic<bool> running_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_;  // the send thread: a changed command, or the way out
  bool changed_ = false;          // under wake_mutex_: a command unlike the last came
  std::atomic<unsigned long> ticks_{0}, late_ticks_{0};
  std::atomic<unsigned long> bad_commands_{0};  // cmd messages not of this robot's motor count
  unsigned long last_ticks_ = 0;
  unsigned long last_exchanges_ = 0;
  SteadyClock::time_point last_report_{};
  std::unique_ptr<ros_util::DiagnosticsTask> diagnostics_;  // /diagnostics
};

}  // namespace radio
}  // namespace prismbot
