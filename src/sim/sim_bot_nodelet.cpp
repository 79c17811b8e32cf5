#include "prismbot/sim/sim_bot_nodelet.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <rosgraph_msgs/Clock.h>

#include <chrono>
#include <pluginlib/class_list_macros.hpp>

#include "prismbot/common/ros_params.h"
#include "prismbot/common/ros_pose.h"
#include "prismbot/sim/plant_solver.h"

namespace prismbot {
namespace sim {

SimBotNodelet::~SimBotNodelet() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void SimBotNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  PlantConfig plant;
  try {
    const ros_util::ParamReader p(pnh, simBotParamTable());
    for (const std::string& w : p.unknown()) NODELET_WARN_STREAM("sim bot: " << w);
    params_.plant_file = p.text("plant_file");
    if (params_.plant_file.empty()) p.fail("plant_file", "is required and not set");
    params_.seed = p.whole("seed");
    params_.speedup = p.number("speedup");
    params_.publish_clock = p.flag("publish_clock");
    params_.clock_start = p.number("clock_start");
    params_.start.x = p.number("start_x");
    params_.start.y = p.number("start_y");
    params_.start.yaw = p.number("start_yaw");
    params_.world_frame = p.text("world_frame");
    params_.base_frame = p.text("base_frame");
    if (params_.base_frame.empty()) {
      params_.base_frame = ros_util::robotNameFromNamespace(nh.getNamespace()) + "/base_link";
    }
    params_.publish_tf = p.flag("publish_tf");
    if (!params_.publish_clock && params_.speedup != 1.0) {
      p.fail("speedup", "must be 1 when publish_clock is false (the sim then runs on wall time)");
    }
    plant = loadSolvedPlant(params_.plant_file);
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("sim bot not started: " << e.what());
    throw;
  }

  rig_ = std::make_unique<SimRig>(plant, static_cast<std::uint64_t>(params_.seed), params_.start);
  base_time_ = params_.publish_clock ? params_.clock_start : ros::WallTime::now().toSec();

  pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("pose", 10);
  if (params_.publish_clock) clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  if (params_.publish_tf) tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  cmd_sub_ =
      nh.subscribe("cmd", 10, &SimBotNodelet::onCommand, this, ros::TransportHints().tcpNoDelay());
  tracked_sub_ = pnh.subscribe("tracked", 1, &SimBotNodelet::onTracked, this);

  NODELET_INFO_STREAM("sim bot '" << plant.name << "' from " << params_.plant_file << ", seed "
                                  << params_.seed << ", speed-up " << params_.speedup << ", "
                                  << plant.mocap.rate << " Hz mocap on " << pose_pub_.getTopic());
  running_ = true;
  thread_ = std::thread(&SimBotNodelet::run, this);
}

void SimBotNodelet::onCommand(const MotorCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(rig_mutex_);
  // The command reaches the robot from the sim's present, whatever its stamp says.
  rig_->sendCommand(rig_->time(), MotorPwm{msg->left, msg->right});
}

void SimBotNodelet::onTracked(const std_msgs::Bool::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(rig_mutex_);
  rig_->setTracking(msg->data);
  NODELET_INFO("sim bot: motion capture %s", msg->data ? "tracking" : "occluded");
}

void SimBotNodelet::publish(const MocapSample& s) {
  geometry_msgs::PoseStamped pose;
  pose.header.stamp = toRos(s.stamp);
  pose.header.frame_id = params_.world_frame;
  ros_util::setPlanarPose(pose.pose, s.pose.x, s.pose.y, s.pose.yaw);
  pose_pub_.publish(pose);
  if (tf_) {
    geometry_msgs::TransformStamped t;
    t.header = pose.header;
    t.child_frame_id = params_.base_frame;
    t.transform.translation.x = s.pose.x;
    t.transform.translation.y = s.pose.y;
    t.transform.rotation = pose.pose.orientation;
    tf_->sendTransform(t);
  }
}

void SimBotNodelet::run() {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  const double clock_period = 0.004;  // s of sim time between /clock messages at least
  double next_clock = 0.0;
  while (running_ && ros::ok()) {
    std::vector<MocapSample> frames;
    double now = 0.0;
    {
      std::lock_guard<std::mutex> lock(rig_mutex_);
      frames = rig_->step();
      now = rig_->time();
    }
    if (params_.publish_clock && (now >= next_clock || !frames.empty())) {
      rosgraph_msgs::Clock c;
      c.clock = toRos(now);
      clock_pub_.publish(c);
      next_clock = now + clock_period;
    }
    for (const MocapSample& f : frames) publish(f);
    if (params_.speedup > 0.0) {
      const auto due = wall_start + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(now / params_.speedup));
      // Sleep only in slices of a couple of ms: finer sleeps cost more than they keep.
      if (due - Clock::now() > std::chrono::milliseconds(2)) std::this_thread::sleep_until(due);
    }
  }
}

}  // namespace sim
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::sim::SimBotNodelet, nodelet::Nodelet)
