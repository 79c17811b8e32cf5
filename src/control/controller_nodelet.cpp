#include "prismbot/control/controller_nodelet.h"

#include <visualization_msgs/Marker.h>

#include <pluginlib/class_list_macros.hpp>
#include <sstream>

#include "prismbot/MotorCommand.h"
#include "prismbot/PlannerAnswer.h"
#include "prismbot/Tracking.h"
#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/common/ros_motor_command.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/common/ros_pose.h"
#include "prismbot/common/ros_robot.h"
#include "prismbot/control/strategy_params.h"

namespace prismbot {
namespace control {
namespace {

// The private parameters below a prefix as a parameter source (see strategy_params.h).
struct Prefixed {
  const ros_util::ParamReader& r;
  std::string prefix;
  double getDouble(const std::string& k, double fallback, double min, double max) const {
    return r.getDouble(prefix + k, fallback, min, max);
  }
  int getInt(const std::string& k, int fallback, int min, int max) const {
    return r.getInt(prefix + k, fallback, min, max);
  }
  bool getBool(const std::string& k, bool fallback) const {
    return r.getBool(prefix + k, fallback);
  }
  std::string getString(const std::string& k, const std::string& fallback) const {
    return r.getString(prefix + k, fallback);
  }
  std::vector<double> getDoubles(const std::string& k, const std::vector<double>& fallback,
                                 double min, double max) const {
    return r.getDoubles(prefix + k, fallback, min, max);
  }
};

ControllerParams readParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  const ros_util::ParamReader p(pnh, controllerParamTable());
  for (const std::string& w : p.unknown()) ROS_WARN_STREAM("controller: " << w);
  ControllerParams c;
  c.strategy.name = p.text("controller");
  ros_util::refuseRenamedRobotParameter(pnh);
  c.robot = p.text("robot_file");
  c.motors = ros_util::loadRobot(pnh.resolveName("robot_file"), c.robot).motorCount();
  c.strategy.diff_drive.motors = c.motors;
  readDiffDriveParams(Prefixed{p, "diff_drive/"}, c.strategy.diff_drive);
  readMdpParams(Prefixed{p, "mdp/"}, c.strategy.mdp);
  const MdpParams& m = c.strategy.mdp;
  c.follower.command_period = p.number("command_period");
  c.follower.stale_timeout = p.number("stale_timeout");
  c.pose_source = p.text("pose_source");
  if (c.pose_source != "mocap" && c.pose_source != "estimator") {
    p.fail("pose_source", "'" + c.pose_source + "' is not mocap or estimator");
  }
  c.max_position_sd = p.number("max_position_sd");
  c.follower.stop_at_end = p.flag("stop_at_end");
  c.path_file = p.text("path_file");
  c.path_closed = p.text("path_closed");
  if (c.path_closed != "auto" && c.path_closed != "true" && c.path_closed != "false") {
    p.fail("path_closed", "'" + c.path_closed + "' is not auto, true or false");
  }
  c.figure8_a = p.number("figure8_a");
  c.figure8_b = p.number("figure8_b");
  c.path_spacing = p.number("path_spacing");
  c.path_offset = p.numbers("path_offset");
  if (c.path_offset.size() != 2) p.fail("path_offset", "must be [x, y] in metres");
  c.world_frame = p.text("world_frame");
  c.base_frame = p.text("base_frame");
  if (c.base_frame.empty()) {
    c.base_frame = ros_util::robotNameFromNamespace(nh.getNamespace()) + "/base_link";
  }
  c.tick_rate = p.number("tick_rate");
  c.trail_length = p.whole("trail_length");
  c.trail_decimation = p.whole("trail_decimation");
  c.diagnostics_period = p.number("diagnostics_period");
  c.floor_robots = p.text("floor_robots");
  c.floor_radii = p.numbers("floor_radii");
  c.footprint_radius = p.number("footprint_radius");
  c.give_way.horizon = p.number("give_way_horizon");
  c.give_way.margin = p.number("give_way_margin");
  c.give_way.cruise_speed = p.number("give_way_cruise_speed");
  c.give_way.imminent = p.number("give_way_imminent");
  c.command_keepalive = p.number("command_keepalive");
  if (c.strategy.name == "mdp" && c.follower.command_period > 0 &&
      std::abs(c.follower.command_period - m.step) > 1e-9) {
    p.fail("command_period", "the MDP plans steps of mdp/step = " + std::to_string(m.step) +
                                 " s; the command period must be 0 (a new command at every "
                                 "pose) or that step");
  }
  if (1.0 / c.tick_rate > 0.5 * c.follower.stale_timeout) {
    p.fail("tick_rate", "must check at least twice per stale_timeout");
  }
  // The cores' own validation, reported under the parameter's name.
  try {
    validate(c.strategy.diff_drive);
    if (c.strategy.name == "mdp") validate(c.strategy.mdp);
    validate(c.follower);
  } catch (const std::invalid_argument& e) {
    throw ros_util::ParameterError(std::string("parameter ") + pnh.getNamespace() + "/" + e.what());
  }
  return c;
}

}  // namespace

ControllerNodelet::~ControllerNodelet() {
  diagnostics_.reset();  // no report of a half-destroyed nodelet
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutting_down_ = true;
  }
  tuning_.reset();    // no retune reaches a strategy being destroyed
  follower_.reset();  // stops the planner's worker first
  // Leave the robot stopped when the controller goes away (the radio's own
  // command timeout covers a controller that dies without getting here).
  if (cmd_pub_ && ros::ok()) sendCommand(MotorPwm::zeros(params_.motors), ros::Time::now());
}

void ControllerNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    params_ = readParams(nh, pnh);
    std::optional<bool> closed;
    if (params_.path_closed != "auto") closed = params_.path_closed == "true";
    PathFileInfo info;
    Path path = params_.path_file.empty()
                    ? Path::figureEight(params_.figure8_a, params_.figure8_b, params_.path_spacing)
                    : Path::loadFile(params_.path_file, params_.path_spacing, closed, &info);
    const std::string described = params_.path_file.empty()
                                      ? "figure-8: " + path.summary()
                                      : Path::describeLoaded(params_.path_file, path, info);
    if (info.looksClosed(path.closed(), path.spacing())) {
      NODELET_WARN_STREAM("path " << described);
    } else {
      NODELET_INFO_STREAM("path " << described);
    }
    const Eigen::Vector2d offset(params_.path_offset[0], params_.path_offset[1]);
    path_ = std::make_unique<Path>(offset.isZero() ? std::move(path) : path.shifted(offset));
    std::unique_ptr<Strategy> strategy = makeStrategy(params_.strategy);
    diff_drive_ = dynamic_cast<DiffDriveStrategy*>(strategy.get());
    if (auto* mdp = dynamic_cast<MdpStrategy*>(strategy.get())) {
      const std::string wrong = planner::motorCountMismatch(mdp->model(), params_.motors);
      if (!wrong.empty()) {
        throw ros_util::ParameterError("parameter " + pnh.resolveName("mdp/model_file") + ": " +
                                       wrong + " (robot file " + pnh.resolveName("robot_file") +
                                       ")");
      }
      const std::string mismatch =
          planner::robotMismatch(mdp->model(), ros_util::robotNameFromNamespace(nh.getNamespace()));
      if (!mismatch.empty()) NODELET_WARN_STREAM("controller: " << mismatch);
      mdp_ = mdp;
    }
    strategy = shareTheFloor(std::move(strategy), nh, pnh);
    if (plansAsynchronously(params_.strategy.name)) {
      auto async = std::make_unique<AsyncStrategy>(
          std::move(strategy),
          [this](const MotorPwm& a, const std::vector<Pose2D>& plan, double seconds,
                 double pose_time) { onPlan(a, plan, seconds, pose_time); });
      planner_ = async.get();
      strategy = std::move(async);
    }
    follower_ = std::make_unique<PathFollower>(*path_, std::move(strategy), params_.follower);
    tuning_ = std::make_unique<LiveTuning>(pnh, mutex_, diff_drive_, mdp_);
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("controller not started: " << e.what());
    throw;
  }

  cmd_pub_ = nh.advertise<MotorCommand>("cmd", 10);
  tracking_pub_ = nh.advertise<Tracking>("tracking", 50);
  path_pub_ = nh.advertise<nav_msgs::Path>("reference_path", 1, true);
  trail_pub_ = nh.advertise<nav_msgs::Path>("trail", 1);
  marker_pub_ = nh.advertise<visualization_msgs::Marker>("robot_marker", 1, true);
  plan_pub_ = nh.advertise<nav_msgs::Path>("plan", 1);
  if (planner_) answer_pub_ = nh.advertise<PlannerAnswer>("planner_answer", 50);
  diagnostics_ = std::make_unique<ros_util::DiagnosticsTask>(
      getNodeHandle(), getPrivateNodeHandle(), getName(), "controller",
      ros_util::robotNameFromNamespace(getNodeHandle().getNamespace()), params_.diagnostics_period,
      [this](diagnostic_updater::DiagnosticStatusWrapper& st) { fillDiagnostics(st); },
      ros_util::DiagnosticsTask::Clock::ros);
  trail_.header.frame_id = params_.world_frame;
  publishReferencePath();
  publishRobotMarker();

  if (params_.pose_source == "estimator") {
    pose_sub_ = nh.subscribe("pose_estimate", 10, &ControllerNodelet::onEstimate, this,
                             ros::TransportHints().tcpNoDelay());
  } else {
    pose_sub_ = nh.subscribe("pose", 10, &ControllerNodelet::onPose, this,
                             ros::TransportHints().tcpNoDelay());
  }
  tick_timer_ =
      nh.createTimer(ros::Duration(1.0 / params_.tick_rate), &ControllerNodelet::onTick, this);
  NODELET_INFO_STREAM("controller '"
                      << params_.strategy.name << "' on a " << path_->length() << " m path ("
                      << (params_.path_file.empty() ? "figure-8" : params_.path_file)
                      << "), command period " << params_.follower.command_period
                      << " s, stale after " << params_.follower.stale_timeout << " s");
}

std::unique_ptr<Strategy> ControllerNodelet::shareTheFloor(std::unique_ptr<Strategy> strategy,
                                                           ros::NodeHandle& nh,
                                                           const ros::NodeHandle& pnh) {
  std::istringstream words(params_.floor_robots);
  std::vector<std::string> names;
  for (std::string w; words >> w;) names.push_back(w);
  if (names.empty()) return strategy;
  const std::string me = nh.getNamespace();
  std::vector<Floor::Robot> robots;
  std::size_t self = names.size();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string ns = names[i].front() == '/' ? names[i] : "/" + names[i];
    if (ns == me) self = i;
    const double r = params_.floor_radii.empty()      ? params_.footprint_radius
                     : i < params_.floor_radii.size() ? params_.floor_radii[i]
                                                      : -1;
    if (r < 0) {
      throw ros_util::ParameterError("parameter " + pnh.resolveName("floor_radii") + ": " +
                                     std::to_string(params_.floor_radii.size()) + " radii for " +
                                     std::to_string(names.size()) + " robots");
    }
    robots.push_back(Floor::Robot{ns, r, static_cast<int>(i), nullptr});
  }
  if (self == names.size()) {
    throw ros_util::ParameterError("parameter " + pnh.resolveName("floor_robots") +
                                   ": does not name this robot (" + me + ")");
  }
  floor_ = std::make_shared<Floor>(robots, params_.give_way.velocity_window,
                                   params_.give_way.stale_after);
  // Its own path is known; the others' come as they publish them (latched).
  floor_->sharePath(self, std::make_shared<const Path>(*path_));
  for (std::size_t i = 0; i < robots.size(); ++i) {
    floor_subs_.push_back(nh.subscribe<geometry_msgs::PoseStamped>(
        robots[i].name + "/pose", 10,
        [this, i](const geometry_msgs::PoseStamped::ConstPtr& m) {
          floor_->observe(i, m->header.stamp.toSec(),
                          Eigen::Vector2d(m->pose.position.x, m->pose.position.y));
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    if (i == self) continue;
    floor_subs_.push_back(nh.subscribe<nav_msgs::Path>(
        robots[i].name + "/reference_path", 1, [this, i](const nav_msgs::Path::ConstPtr& m) {
          std::vector<Eigen::Vector2d> pts;
          for (const auto& p : m->poses) pts.emplace_back(p.pose.position.x, p.pose.position.y);
          // A closed path is published with its first point again at the end.
          const bool closed = pts.size() > 2 && (pts.front() - pts.back()).norm() < 1e-9;
          if (closed) pts.pop_back();
          if (pts.size() < 2) return;
          try {
            floor_->sharePath(i, std::make_shared<const Path>(pts, closed, params_.path_spacing));
          } catch (const std::exception& e) {
            NODELET_WARN_STREAM_THROTTLE(
                10, "shared floor: " << floor_->robot(i).name << "'s path not taken: " << e.what());
          }
        }));
  }
  auto y = std::make_unique<YieldingStrategy>(std::move(strategy), floor_, self, params_.give_way);
  yielding_ = y.get();
  NODELET_INFO_STREAM("shared floor: " << names.size() << " robots, this one " << self + 1
                                       << " in priority");
  return y;
}

void ControllerNodelet::sendCommand(const MotorPwm& pwm, const ros::Time& stamp) {
  cmd_pub_.publish(ros_util::motorCommand(pwm, stamp));
  last_command_ = pwm;
  last_command_time_ = stamp;
}

void ControllerNodelet::onPose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  const auto& q = msg->pose.orientation;
  // A non-finite position or a quaternion that is no orientation: not finite,
  // rejected by the follower, motors stopped.
  const Pose2D pose = planarPose(msg->pose.position.x, msg->pose.position.y, q.x, q.y, q.z, q.w);
  if (msg->header.frame_id != params_.world_frame) {
    NODELET_WARN_STREAM_THROTTLE(5.0, "pose in frame '" << msg->header.frame_id << "', expected '"
                                                        << params_.world_frame << "'");
  }
  const ros::Time now = ros::Time::now();
  std::lock_guard<std::mutex> lock(mutex_);
  had_pose_ = true;
  const FollowerOutput out = follower_->onPose(msg->header.stamp.toSec(), now.toSec(), pose);
  if (out.command) {
    sendCommand(*out.command, now);
    zero_sent_ = out.command->isZero();
  }
  // A pose that started no solve is answered at once (a solve's answer comes from onPlan).
  if (planner_ && !out.decided) publishAnswer(msg->header.stamp, nullptr, 0.0, false);
  if (!out.accepted) {
    if (!isFinite(pose))
      NODELET_WARN_THROTTLE(1.0, "non-finite or degenerate pose: motors stopped");
    return;
  }
  Tracking t;
  t.header = msg->header;
  t.cross_track_error = out.tracking.cross_track;
  t.heading_error = out.tracking.heading;
  t.progress = out.tracking.progress;
  t.path_position = out.tracking.path_position;
  t.path_length = path_->length();
  t.lap = out.tracking.lap;
  t.finished = out.tracking.finished;
  tracking_pub_.publish(t);

  if (params_.trail_length > 0 && pose_count_++ % params_.trail_decimation == 0) {
    geometry_msgs::PoseStamped p = *msg;
    trail_.poses.push_back(p);
    if (static_cast<int>(trail_.poses.size()) > params_.trail_length) {
      trail_.poses.erase(trail_.poses.begin());
    }
    trail_.header.stamp = msg->header.stamp;
    trail_pub_.publish(trail_);
  }
}

void ControllerNodelet::onEstimate(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  // The position's largest standard deviation: the bound a long occlusion
  // crosses, after which the estimate is not taken and the pose goes stale.
  const auto& c = msg->pose.covariance;
  const double a = c[0], b = c[1], d = c[7];
  const double largest = 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_estimate_sd_ = std::sqrt(std::max(largest, 0.0));
    if (!(last_estimate_sd_ <= params_.max_position_sd)) {
      ++estimates_refused_;
      NODELET_WARN_THROTTLE(1.0,
                            "pose estimate's doubt %.2f mm above max_position_sd %.2f mm: "
                            "not taken (the motors stop after stale_timeout)",
                            1e3 * last_estimate_sd_, 1e3 * params_.max_position_sd);
      return;
    }
  }
  auto pose = boost::make_shared<geometry_msgs::PoseStamped>();
  pose->header = msg->header;
  pose->pose = msg->pose.pose;
  onPose(pose);
}

void ControllerNodelet::onTick(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (const auto stop = follower_->onTick(ros::Time::now().toSec())) {
    if (!had_pose_) {
      NODELET_INFO_THROTTLE(5.0, "waiting for the first pose on %s", pose_sub_.getTopic().c_str());
    } else if (!zero_sent_) {
      NODELET_WARN("no fresh pose for %.3f s: motors stopped", params_.follower.stale_timeout);
    }
    // Repeated while stale, so a radio that joins late still hears it.
    sendCommand(*stop, ros::Time::now());
    zero_sent_ = true;
  } else if (last_command_ &&
             (ros::Time::now() - last_command_time_).toSec() >= params_.command_keepalive) {
    // A command held for a whole model step is repeated, so the radio's
    // command timeout (0.2 s) keeps meaning "the controller is gone".
    sendCommand(*last_command_, ros::Time::now());
  }
}

void ControllerNodelet::publishAnswer(const ros::Time& pose_stamp, const MotorPwm* action,
                                      double solve_seconds, bool sent) {
  PlannerAnswer a;
  a.header.stamp = pose_stamp;
  a.header.frame_id = params_.world_frame;
  a.solved = action != nullptr;
  a.sent = sent;
  if (action) a.pwm = ros_util::pwmField(*action);
  a.solve_time = solve_seconds;
  answer_pub_.publish(a);
}

void ControllerNodelet::onPlan(const MotorPwm& action, const std::vector<Pose2D>& plan,
                               double solve_seconds, double pose_time) {
  const ros::Time now = ros::Time::now();
  std::lock_guard<std::mutex> lock(mutex_);
  // A solve that finishes after the pose went stale must not restart the motors.
  const bool send = !shutting_down_ && !follower_->stopped();
  if (send) {
    sendCommand(action, now);
    zero_sent_ = action.isZero();
  }
  if (!shutting_down_) publishAnswer(ros::Time(pose_time), &action, solve_seconds, send);
  if (!send) return;
  if (solve_seconds > 0.5 * params_.follower.stale_timeout) {
    NODELET_WARN_THROTTLE(5.0, "planner solve took %.1f ms", 1e3 * solve_seconds);
  }
  if (plan_pub_.getNumSubscribers() == 0) return;
  nav_msgs::Path msg;
  msg.header.frame_id = params_.world_frame;
  msg.header.stamp = now;
  for (const Pose2D& q : plan) {
    geometry_msgs::PoseStamped ps;
    ps.header = msg.header;
    ros_util::setPlanarPose(ps.pose, q.x, q.y, q.yaw);
    msg.poses.push_back(ps);
  }
  plan_pub_.publish(msg);
}

void ControllerNodelet::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  auto add = [&st](const std::string& key, const std::string& value) {
    ros_util::addValue(st, key, value);
  };
  const auto number = ros_util::formatNumber;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!follower_) return;
    add("strategy", params_.strategy.name);
    add("stopped", follower_->stopped() ? "true" : "false");
    add("rejected poses", std::to_string(follower_->rejectedPoses()));
    add("pose source", params_.pose_source);
    if (yielding_)
      add("decisions that gave way (shared floor)", std::to_string(yielding_->yields()));
    if (params_.pose_source == "estimator") {
      add("estimate position sd mm",
          last_estimate_sd_ < 0 ? "none" : number(1e3 * last_estimate_sd_, "%.3f"));
      add("estimates above max_position_sd", std::to_string(estimates_refused_));
    }
  }
  st.level = diagnostic_msgs::DiagnosticStatus::OK;
  st.message = "running";
  if (planner_) {
    const PlannerStats now = planner_->stats();
    const unsigned long solves = now.solves - last_stats_.solves;
    const unsigned long overruns = now.overruns - last_stats_.overruns;
    add("planner solves", std::to_string(now.solves));
    add("planner overruns", std::to_string(now.overruns));
    add("planner overruns since last report", std::to_string(overruns));
    add("planner last solve ms", number(1e3 * now.last_solve_s, "%.3f"));
    add("planner max solve ms", number(1e3 * now.max_solve_s, "%.3f"));
    add("planner mean solve ms",
        number(solves > 0 ? 1e3 * (now.total_solve_s - last_stats_.total_solve_s) / solves : 0.0,
               "%.3f"));
    if (overruns > 0) {
      st.level = diagnostic_msgs::DiagnosticStatus::WARN;
      st.message = std::to_string(overruns) + " poses came while the planner was still solving";
    }
    last_stats_ = now;
  }
  if (mdp_) {
    const SessionSnapshot s = mdp_->sessionSnapshot();
    if (s.enabled) {
      add("session steps (accepted, rejected)",
          std::to_string(s.accepted) + ", " + std::to_string(s.rejected));
      add("session rotation rad (sd)",
          number(s.rotation, "%.4f") + " (" + number(s.rotation_sd, "%.4f") + ")");
      add("session speed scale (sd)",
          number(s.scale, "%.3f") + " (" + number(s.scale_sd, "%.3f") + ")");
      add("session turn bias rad/m (sd)",
          number(s.curvature, "%.3f") + " (" + number(s.curvature_sd, "%.3f") + ")");
    }
  }
}

void ControllerNodelet::publishReferencePath() {
  nav_msgs::Path msg;
  msg.header.frame_id = params_.world_frame;
  msg.header.stamp = ros::Time::now();
  const auto& pts = path_->points();
  for (std::size_t i = 0; i <= pts.size(); ++i) {
    if (i == pts.size() && !path_->closed()) break;
    const Eigen::Vector2d& p = pts[i % pts.size()];
    geometry_msgs::PoseStamped ps;
    ps.header = msg.header;
    const double segments = static_cast<double>(path_->closed() ? pts.size() : pts.size() - 1);
    const double yaw = path_->headingAt(path_->length() * static_cast<double>(i) / segments);
    ros_util::setPlanarPose(ps.pose, p.x(), p.y(), yaw);
    msg.poses.push_back(ps);
  }
  path_pub_.publish(msg);
}

void ControllerNodelet::publishRobotMarker() {
  // A small triangular prism in the robot's frame, its apex pointing forward (+x).
  visualization_msgs::Marker m;
  m.header.frame_id = params_.base_frame;
  m.ns = "prismbot";
  m.id = 0;
  m.type = visualization_msgs::Marker::TRIANGLE_LIST;
  m.action = visualization_msgs::Marker::ADD;
  m.frame_locked = true;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.r = 0.95f;
  m.color.g = 0.45f;
  m.color.b = 0.1f;
  m.color.a = 1.0f;
  const double L = 0.03, W = 0.025, H = 0.012;  // m, about the real robot's size
  auto pt = [](double x, double y, double z) {
    geometry_msgs::Point p;
    p.x = x, p.y = y, p.z = z;
    return p;
  };
  const geometry_msgs::Point a0 = pt(L * 0.6, 0, 0), b0 = pt(-L * 0.4, W / 2, 0),
                             c0 = pt(-L * 0.4, -W / 2, 0);
  const geometry_msgs::Point a1 = pt(L * 0.6, 0, H), b1 = pt(-L * 0.4, W / 2, H),
                             c1 = pt(-L * 0.4, -W / 2, H);
  // Counter-clockwise seen from outside, so rviz lights the faces we look at.
  const geometry_msgs::Point tris[][3] = {{a0, c0, b0}, {a1, b1, c1}, {a0, b1, a1}, {a0, b0, b1},
                                          {a0, c1, c0}, {a0, a1, c1}, {b0, c1, b1}, {b0, c0, c1}};
  for (const auto& t : tris) {
    for (const auto& p : t) m.points.push_back(p);
  }
  marker_pub_.publish(m);
}

}  // namespace control
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::control::ControllerNodelet, nodelet::Nodelet)
