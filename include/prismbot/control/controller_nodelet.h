// The path-following controller as a nodelet: pose in; cmd, tracking,
// reference_path (latched), trail, the robot's marker, the planner's `plan`
// and /diagnostics out. The strategy (diff_drive or mdp) is chosen by the
// `controller` parameter; the MDP solves on a worker thread (AsyncStrategy),
// so the pose callback never waits for it, and its action is sent the moment
// its solve finishes.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/control/async_strategy.h"
#include "prismbot/control/controller_params.h"
#include "prismbot/control/mdp_strategy.h"
#include "prismbot/control/path_follower.h"
#include "prismbot/control/ros_live_tuning.h"
#include "prismbot/control/strategy_factory.h"

namespace prismbot {
namespace control {

class ControllerNodelet : public nodelet::Nodelet {
 public:
  ~ControllerNodelet() override;

 private:
  void onInit() override;
  void onPose(const geometry_msgs::PoseStamped::ConstPtr& msg);
  // pose_source estimator: an estimate within max_position_sd goes on as a pose.
  void onEstimate(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  void onTick(const ros::TimerEvent&);
  void onPlan(const MotorPwm& action, const std::vector<Pose2D>& plan, double solve_seconds,
              double pose_time);
  // planner_answer for the pose stamped pose_stamp: the solve's action (null:
  // no solve) and whether it was sent. Called with mutex_ held.
  void publishAnswer(const ros::Time& pose_stamp, const MotorPwm* action, double solve_seconds,
                     bool sent);
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  void sendCommand(const MotorPwm& pwm, const ros::Time& stamp);
  void publishReferencePath();
  void publishRobotMarker();
  // floor_robots set: the strategy wrapped to give way, the others' poses and
  // paths subscribed; else the strategy as it is.
  std::unique_ptr<Strategy> shareTheFloor(std::unique_ptr<Strategy> strategy, ros::NodeHandle& nh,
                                          const ros::NodeHandle& pnh);

  ControllerParams params_;
  std::unique_ptr<Path> path_;
  std::unique_ptr<PathFollower> follower_;
  std::mutex mutex_;
  AsyncStrategy* planner_ = nullptr;  // owned by follower_; set for the MDP
  MdpStrategy* mdp_ = nullptr;        // owned by follower_ (inside planner_): its session estimate
  DiffDriveStrategy* diff_drive_ = nullptr;  // owned by follower_, for the diff drive
  std::unique_ptr<LiveTuning> tuning_;       // dynamic_reconfigure of the strategy's gains
  std::shared_ptr<Floor> floor_;             // a shared floor: every robot's poses and paths
  YieldingStrategy* yielding_ = nullptr;     // owned by follower_, on a shared floor
  std::vector<ros::Subscriber> floor_subs_;
  ros::Publisher cmd_pub_, tracking_pub_, path_pub_, trail_pub_, marker_pub_, plan_pub_,
      answer_pub_;
  ros::Subscriber pose_sub_;
  ros::Timer tick_timer_;
  bool shutting_down_ = false;  // under mutex_: late plans are dropped
  PlannerStats last_stats_;     // at the previous diagnostics report
  nav_msgs::Path trail_;
  unsigned pose_count_ = 0;
  bool zero_sent_ = false;
  std::optional<MotorPwm> last_command_;
  ros::Time last_command_time_;
  bool had_pose_ = false;
  double last_estimate_sd_ = -1;         // m, the last pose estimate's (estimator source)
  unsigned long estimates_refused_ = 0;  // above max_position_sd
  std::unique_ptr<ros_util::DiagnosticsTask> diagnostics_;  // /diagnostics
};

}  // namespace control
}  // namespace prismbot
