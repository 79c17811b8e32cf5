#include "prismbot/sim/fleet_sim_nodelet.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>

#include <chrono>
#include <pluginlib/class_list_macros.hpp>

#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/common/ros_motor_command.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/common/ros_pose.h"

namespace prismbot {
namespace sim {

FleetSimNodelet::~FleetSimNodelet() {
  diagnostics_.reset();  // no report of a half-destroyed nodelet
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void FleetSimNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    const ros_util::ParamReader p(pnh, fleetSimParamTable());
    for (const std::string& w : p.unknown()) NODELET_WARN_STREAM("fleet sim: " << w);
    params_.robots_file = p.text("robots_file");
    if (params_.robots_file.empty()) p.fail("robots_file", "is required and not set");
    params_.world_frame = p.text("world_frame");
    params_.publish_tf = p.flag("publish_tf");
    params_.contact_period = p.number("contact_period");
    params_.diagnostics_period = p.number("diagnostics_period");
    fleet_ =
        std::make_unique<FleetSim>(loadFleetRobots(params_.robots_file), params_.contact_period);
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("fleet sim not started: " << e.what());
    throw;
  }
  base_time_ = ros::WallTime::now().toSec();
  mailbox_.resize(fleet_->size());  // before the first cmd can come
  for (std::size_t i = 0; i < fleet_->size(); ++i) {
    ros::NodeHandle robot(nh, "/" + fleet_->name(i));
    motors_.push_back(fleet_->rig(i).plant().motors());
    pose_pubs_.push_back(robot.advertise<geometry_msgs::PoseStamped>("pose", 10));
    cmd_subs_.push_back(robot.subscribe<MotorCommand>(
        "cmd", 10, [this, i](const MotorCommand::ConstPtr& m) { onCommand(i, m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  if (params_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  diagnostics_ = std::make_unique<ros_util::DiagnosticsTask>(
      getNodeHandle(), getPrivateNodeHandle(), getName(), "fleet sim", params_.robots_file,
      params_.diagnostics_period,
      [this](diagnostic_updater::DiagnosticStatusWrapper& st) { fillDiagnostics(st); },
      ros_util::DiagnosticsTask::Clock::wall);
  NODELET_INFO_STREAM("fleet sim: " << fleet_->size() << " robots from " << params_.robots_file
                                    << ", one clock (wall time)");
  running_ = true;
  thread_ = std::thread(&FleetSimNodelet::run, this);
}

void FleetSimNodelet::onCommand(std::size_t robot, const MotorCommand::ConstPtr& msg) {
  MotorPwm pwm;
  try {
    pwm = ros_util::fromPwmField(msg->pwm, motors_[robot]);
  } catch (const std::invalid_argument& e) {
    const unsigned long n = ++dropped_commands_;
    NODELET_WARN_THROTTLE(1.0, "fleet sim: %s: command dropped (%lu so far): %s",
                          fleet_->name(robot).c_str(), n, e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mailbox_mutex_);
  mailbox_[robot] = pwm;
}

void FleetSimNodelet::run() {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  std::vector<std::vector<MocapSample>> frames(fleet_->size());
  std::vector<Contact> contacts;
  std::vector<geometry_msgs::TransformStamped> transforms;
  std::vector<std::optional<MotorPwm>> posted(mailbox_.size());  // swapped with the mailbox
  while (running_ && ros::ok()) {
    double now = 0.0;
    {
      {
        std::lock_guard<std::mutex> lock(mailbox_mutex_);
        posted.swap(mailbox_);
      }
      std::lock_guard<std::mutex> lock(mutex_);
      // A command reaches its robot from the sim's present, whatever its stamp says.
      for (std::size_t i = 0; i < posted.size(); ++i) {
        if (posted[i]) fleet_->sendCommand(i, fleet_->time(), *posted[i]);
        posted[i].reset();  // empty again before it goes back as the mailbox
      }
      fleet_->step();
      now = fleet_->time();
      for (std::size_t i = 0; i < fleet_->size(); ++i) frames[i] = fleet_->frames(i);
      contacts = fleet_->newContacts();
    }
    transforms.clear();
    for (std::size_t i = 0; i < frames.size(); ++i) {
      for (const MocapSample& s : frames[i]) {
        geometry_msgs::PoseStamped pose;
        pose.header.stamp = toRos(s.stamp);
        pose.header.frame_id = params_.world_frame;
        ros_util::setPlanarPose(pose.pose, s.pose.x, s.pose.y, s.pose.yaw);
        pose_pubs_[i].publish(pose);
        if (tf_) transforms.push_back(ros_util::transformTo(pose, fleet_->name(i) + "/base_link"));
      }
    }
    if (tf_ && !transforms.empty()) tf_->sendTransform(transforms);
    for (const Contact& c : contacts) {
      NODELET_WARN("fleet sim: contact between %s and %s at %.2f s (centres %.3f m apart)",
                   fleet_->name(c.a).c_str(), fleet_->name(c.b).c_str(), c.t, c.distance);
    }
    const auto due = wall_start + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(now));
    const double lag = std::chrono::duration<double>(Clock::now() - due).count();
    if (lag > max_lag_) max_lag_ = lag;
    // Sleep only in slices of a couple of ms: finer sleeps cost more than they keep.
    if (due - Clock::now() > std::chrono::milliseconds(2)) std::this_thread::sleep_until(due);
  }
}

void FleetSimNodelet::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  std::size_t contacts = 0;
  double contact_s = 0.0, now = 0.0;
  PairApproach closest;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    contacts = fleet_->contacts().contacts().size();
    contact_s = fleet_->contacts().contactSeconds();
    closest = fleet_->contacts().closest();
    now = fleet_->time();
  }
  const auto number = ros_util::formatNumber;
  auto add = [&st](const std::string& key, const std::string& value) {
    ros_util::addValue(st, key, value);
  };
  add("robots", std::to_string(fleet_->size()));
  add("sim time s", number(now, "%.2f"));
  add("max lag behind wall clock ms", number(1e3 * max_lag_.load(), "%.1f"));
  add("contacts", std::to_string(contacts));
  add("contact seconds (pairs summed)", number(contact_s, "%.2f"));
  if (fleet_->size() > 1) {
    add("closest pair", fleet_->name(closest.a) + " and " + fleet_->name(closest.b));
    add("closest distance m", number(closest.distance, "%.3f"));
    add("closest clearance m", number(closest.clearance, "%.3f"));
  }
  add("dropped commands (wrong motor count)", std::to_string(dropped_commands_.load()));
  st.level = contacts > 0 ? diagnostic_msgs::DiagnosticStatus::WARN
                          : diagnostic_msgs::DiagnosticStatus::OK;
  st.message = contacts > 0 ? std::to_string(contacts) + " contacts between robots" : "no contacts";
}

}  // namespace sim
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::sim::FleetSimNodelet, nodelet::Nodelet)
