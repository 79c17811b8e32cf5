// The simulated Prism bot as a nodelet: stands in for radio, robot and motion
// capture on the same topics (cmd in; pose and TF out) and drives /clock.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "prismbot/MotorCommand.h"
#include "prismbot/PlannerAnswer.h"
#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/common/ros_senses.h"
#include "prismbot/sim/sim_bot_params.h"
#include "prismbot/sim/sim_rig.h"
#include "std_msgs/Bool.h"

namespace prismbot {
namespace sim {

class SimBotNodelet : public nodelet::Nodelet {
 public:
  ~SimBotNodelet() override;

 private:
  void onInit() override;
  void run();
  void onCommand(const MotorCommand::ConstPtr& msg);
  // The command a message's pwm field carries; none (counted, warned) when it
  // is not one PWM per motor of the plant.
  std::optional<MotorPwm> commandOf(const std::vector<std::uint16_t>& pwm);
  void onTracked(const std_msgs::Bool::ConstPtr& msg);
  void publish(const MocapSample& sample);
  // Lockstep with the controller's planner (sim_bot_params.h, lockstep).
  void onAnswer(const PlannerAnswer::ConstPtr& msg);
  // After frames went out: wait (wall time) until the planner answered the newest.
  void awaitAnswer(double newest_stamp);
  // The answers received: each solve's command at the sim time its solve ends.
  void applyAnswers();
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  ros::Time toRos(double t) const { return ros::Time(base_time_ + t); }

  SimBotParams params_;
  std::unique_ptr<SimRig> rig_;
  std::mutex rig_mutex_;
  double base_time_ = 0.0;
  ros::Publisher pose_pub_, clock_pub_;
  ros::Subscriber cmd_sub_, tracked_sub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<ros_util::SensePublisher> senses_;  // imu, battery, log (params_.senses)
  double next_battery_ = 0.0;                         // s of sim time
  void publishSenses(const std::vector<ImuSample>& imu, double now, double volts);
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<unsigned long> rejected_commands_{0};

  bool lockstep_ = false;  // configured: lockstep and faster (or slower) than real time
  std::mutex answer_mutex_;
  std::condition_variable answered_;
  std::deque<PlannerAnswer> answers_;              // received, not yet applied
  std::deque<std::pair<double, double>> waiting_;  // frames out: (stamp, arrival), sim s
  double newest_answered_ = -1.0;                  // sim s: the newest pose stamp answered
  std::atomic<bool> answering_{false};             // a planner answers: wait for it
  double planner_free_at_ = 0.0;                   // sim s: when the planner's last solve ends
  struct LockstepStats {
    unsigned long answers = 0, solves = 0, overruns = 0, timeouts = 0;
    double max_solve = 0.0;  // s
  } stats_;                  // under answer_mutex_
  ros::Subscriber answer_sub_;
  std::unique_ptr<ros_util::DiagnosticsTask> diagnostics_;  // /diagnostics
};

}  // namespace sim
}  // namespace prismbot
