// The simulated fleet as one nodelet: every robot of a fleet in one thread on
// one clock (wall time), each its own plant, on its own topics (<robot>/cmd
// in; <robot>/pose and TF out, as motion capture would), and the contacts
// between their footprint discs in /diagnostics and the log.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "prismbot/MotorCommand.h"
#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/sim/fleet_sim.h"
#include "prismbot/sim/fleet_sim_params.h"

namespace prismbot {
namespace sim {

class FleetSimNodelet : public nodelet::Nodelet {
 public:
  ~FleetSimNodelet() override;

 private:
  void onInit() override;
  void run();
  void onCommand(std::size_t robot, const MotorCommand::ConstPtr& msg);
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  ros::Time toRos(double t) const { return ros::Time(base_time_ + t); }

  FleetSimParams params_;
  std::unique_ptr<FleetSim> fleet_;
  std::vector<int> motors_;
  std::mutex mutex_;  // fleet_
  // Commands not yet applied, the newest per robot. The cmd callbacks only
  // post here (their own short lock), so fifty robots' commands never wait
  // for a physics step, nor hold up the callback thread they share with
  // controllers.
  std::mutex mailbox_mutex_;
  std::vector<std::optional<MotorPwm>> mailbox_;
  double base_time_ = 0.0;
  std::vector<ros::Publisher> pose_pubs_;
  std::vector<ros::Subscriber> cmd_subs_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::atomic<unsigned long> dropped_commands_{0};
  std::atomic<double> max_lag_{0.0};
  std::atomic<bool> running_{false};
  std::thread thread_;
  std::unique_ptr<ros_util::DiagnosticsTask> diagnostics_;  // /diagnostics
};

}  // namespace sim
}  // namespace prismbot
