#include "prismbot/mocap/mocap_nodelet.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>

#include <algorithm>
#include <pluginlib/class_list_macros.hpp>

#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/common/ros_params.h"
#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace mocap {
namespace {

MocapParams readParams(const ros::NodeHandle& pnh) {
  const ros_util::ParamReader p(pnh, mocapParamTable());
  for (const std::string& w : p.unknown()) ROS_WARN_STREAM("mocap: " << w);
  MocapParams c;
  c.stream = p.text("stream");
  if (c.stream != "natnet" && c.stream != "vrpn") {
    p.fail("stream", "'" + c.stream + "' is not 'natnet' or 'vrpn'");
  }
  const std::string server = p.text("server");
  const std::string local = p.text("local_address");
  auto check_ip = [&p](const std::string& name, const std::string& ip) {
    if (ip.empty()) return;
    try {
      net::address(ip, 0);
    } catch (const std::exception& e) {
      p.fail(name, e.what());
    }
  };
  check_ip("local_address", local);
  NatNetClientConfig& n = c.natnet;
  n.server = server;
  n.local_address = local;
  n.command_port = static_cast<std::uint16_t>(p.whole("command_port"));
  n.data_port = static_cast<std::uint16_t>(p.whole("data_port"));
  n.multicast_group = p.text("multicast_group");
  const std::string connection = p.text("connection");
  if (connection != "multicast" && connection != "unicast") {
    p.fail("connection", "'" + connection + "' is not 'multicast' or 'unicast'");
  }
  n.multicast = connection == "multicast";
  n.version = p.text("natnet_version");
  if (!n.version.empty()) {
    try {
      natnet::parseVersion(n.version);
    } catch (const std::invalid_argument& e) {
      p.fail("natnet_version", e.what());
    }
  }
  n.keepalive_s = p.number("keepalive_period");
  VrpnClientConfig& v = c.vrpn;
  v.server = server.empty() ? "127.0.0.1" : server;
  v.local_address = local;
  v.port = static_cast<std::uint16_t>(p.whole("vrpn_port"));
  const std::string mode = p.text("vrpn_connection");
  if (mode != "tcp" && mode != "udp_callback") {
    p.fail("vrpn_connection", "'" + mode + "' is not 'tcp' or 'udp_callback'");
  }
  v.udp_callback = mode == "udp_callback";
  const std::string clock = p.text("vrpn_clock");
  if (clock != "server" && clock != "mapped") {
    p.fail("vrpn_clock", "'" + clock + "' is not 'server' or 'mapped'");
  }
  v.use_server_clock = clock == "server";
  v.retry_s = p.number("reconnect_period");
  if (c.stream == "natnet") check_ip("server", server);
  const std::string up = p.text("up_axis");
  if (up != "y" && up != "z")
    p.fail("up_axis", "'" + up + "' is not 'y' (Motive's default) or 'z'");
  c.y_up = up == "y";
  c.bodies_file = p.text("bodies_file");
  c.rigid_body = p.text("rigid_body");
  c.yaw_offset = p.number("yaw_offset");
  if (c.bodies_file.empty() && c.rigid_body.empty()) {
    p.fail("bodies_file", "is needed (or rigid_body, for one robot in this namespace)");
  }
  c.world_frame = p.text("world_frame");
  c.publish_tf = p.flag("publish_tf");
  c.stale_after = p.number("stale_after");
  c.diagnostics_period = p.number("diagnostics_period");
  return c;
}

}  // namespace

MocapNodelet::~MocapNodelet() {
  diagnostics_.reset();  // no report of a half-destroyed nodelet
  if (natnet_) natnet_->stop();
  if (vrpn_) vrpn_->stop();
}

StreamCounters& MocapNodelet::counters() {
  return natnet_ ? natnet_->session().counters() : vrpn_->session().counters();
}

void MocapNodelet::onInit() {
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  const Logger log = ros_util::rosLogger(getName());
  try {
    params_ = readParams(pnh);
    const std::string given = params_.bodies_file.empty() ? "rigid_body" : "bodies_file";
    try {
      if (params_.bodies_file.empty()) {
        // One robot: the rigid body named rigid_body is this namespace's
        // robot; in the root namespace, the default robot's.
        std::string robot = getNodeHandle().getNamespace();
        if (robot.empty() || robot == "/") {
          robot = "prismbot";
          NODELET_INFO_STREAM("mocap: in the root namespace, rigid body '"
                              << params_.rigid_body
                              << "' is robot 'prismbot' (/prismbot/pose); __ns:=NAME for another");
        }
        bodies_ = std::make_unique<BodyMap>(
            std::vector<BodyEntry>{BodyEntry{params_.rigid_body, -1, robot, params_.yaw_offset}});
      } else {
        bodies_ = std::make_unique<BodyMap>(BodyMap::loadFile(params_.bodies_file));
      }
    } catch (const YamlError& e) {
      throw ros_util::ParameterError("parameter " + pnh.getNamespace() + "/" + given + ": " +
                                     e.what());
    }
    // A robot's name resolves like any ROS name: relative ones in this
    // nodelet's namespace, so two listeners can run side by side.
    ros::NodeHandle& nh = getNodeHandle();
    for (const BodyEntry& e : bodies_->entries()) {
      Robot r;
      r.pub = nh.advertise<geometry_msgs::PoseStamped>(e.robot + "/pose", 50);
      r.base_frame = ros_util::robotNameFromNamespace(nh.resolveName(e.robot)) + "/base_link";
      robots_[e.robot] = r;
      if (!e.name.empty()) params_.vrpn.trackers.push_back(e.name);  // VRPN has no ids
    }
    tf_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    auto sink = [this](const BodyPose& p) { onPose(p); };
    if (params_.stream == "natnet") {
      natnet_ = std::make_unique<NatNetClient>(params_.natnet, sink, log);
      natnet_->start();
    } else {
      vrpn_ = std::make_unique<VrpnClient>(params_.vrpn, sink, log);
      vrpn_->start();
    }
  } catch (const std::exception& e) {
    NODELET_FATAL_STREAM("mocap not started: " << e.what());
    throw;
  }
  diagnostics_ = std::make_unique<ros_util::DiagnosticsTask>(
      getNodeHandle(), getPrivateNodeHandle(), getName(), "mocap", params_.stream,
      params_.diagnostics_period,
      [this](diagnostic_updater::DiagnosticStatusWrapper& st) { fillDiagnostics(st); },
      ros_util::DiagnosticsTask::Clock::wall);
  NODELET_INFO_STREAM(
      "mocap: " << params_.stream << " from "
                << (params_.stream == "natnet"
                        ? (params_.natnet.server.empty() ? "(discovery)" : params_.natnet.server) +
                              (params_.natnet.multicast ? " (multicast " : " (unicast ") +
                              params_.natnet.multicast_group + ")"
                        : params_.vrpn.server + ":" + std::to_string(params_.vrpn.port))
                << ", " << robots_.size() << " robot(s), "
                << (params_.y_up ? "Y-up converted to Z-up" : "Z-up"));
}

void MocapNodelet::onPose(const BodyPose& in) {
  const BodyEntry* e = bodies_->find(in);
  if (!e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++unmapped_;
    ++unmapped_names_[in.name.empty() ? "id " + std::to_string(in.id) : in.name];
    return;
  }
  BodyPose p = in;
  if (params_.y_up) yUpToZUp(p);
  removeYawOffset(p, e->yaw_offset);
  geometry_msgs::PoseStamped msg;
  msg.header.stamp = ros::Time(p.stamp_s);
  msg.header.frame_id = params_.world_frame;
  msg.pose.position.x = p.position[0];
  msg.pose.position.y = p.position[1];
  msg.pose.position.z = p.position[2];
  msg.pose.orientation.x = p.orientation[0];
  msg.pose.orientation.y = p.orientation[1];
  msg.pose.orientation.z = p.orientation[2];
  msg.pose.orientation.w = p.orientation[3];
  std::lock_guard<std::mutex> lock(mutex_);
  Robot& r = robots_[e->robot];
  r.pub.publish(msg);
  if (params_.publish_tf) {
    geometry_msgs::TransformStamped t;
    t.header = msg.header;
    t.child_frame_id = r.base_frame;
    t.transform.translation.x = p.position[0];
    t.transform.translation.y = p.position[1];
    t.transform.translation.z = p.position[2];
    t.transform.rotation = msg.pose.orientation;
    tf_->sendTransform(t);
  }
  r.stats.add(p.arrival_s, p.latency_s, net::wallNow() - p.arrival_s);
}

void MocapNodelet::fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  const double now = net::wallNow();
  const double elapsed = last_report_ > 0 ? now - last_report_ : 0;
  StreamCounters& c = counters();
  st.hardware_id = params_.stream == "natnet"
                       ? natnet_->serverAddress()
                       : params_.vrpn.server + ":" + std::to_string(params_.vrpn.port);
  auto add = [&st](const std::string& key, const std::string& value) {
    ros_util::addValue(st, key, value);
  };
  const auto number = ros_util::formatNumber;
  const unsigned long frames = c.frames;
  add("stream", params_.stream);
  if (natnet_) {
    const NatNetSession& s = natnet_->session();
    add("NatNet version", s.version().known() ? s.version().str() : "unknown yet");
    add("server", s.haveServerInfo()
                      ? s.serverInfo().app_name + " " + s.serverInfo().app_version.str()
                      : "no answer yet");
    add("model definitions", s.haveModels() ? "received" : "not yet");
    add("last malformed", natnet_->session().lastError());
    add("datagrams from other hosts (dropped)", std::to_string(c.foreign.load()));
    add("other hosts", natnet_->foreignSenders());
  } else {
    add("connected", vrpn_->connected() ? "true" : "false");
    add("last error", vrpn_->lastError());
    add("reconnects", std::to_string(c.reconnects.load()));
  }
  add("frame rate Hz", number(elapsed > 0 ? (frames - last_frames_) / elapsed : 0, "%.1f"));
  add("datagrams", std::to_string(c.datagrams.load()));
  add("frames", std::to_string(frames));
  add("malformed (dropped)", std::to_string(c.malformed.load()));
  add("degenerate poses (NaN or no orientation; dropped)", std::to_string(c.degenerate.load()));
  add("occluded bodies (not published)", std::to_string(c.untracked.load()));
  add("before version or models known", std::to_string(c.not_ready.load()));
  st.level = diagnostic_msgs::DiagnosticStatus::OK;
  st.message = "tracking";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    add("poses of unmapped bodies", std::to_string(unmapped_));
    std::string stale;
    for (auto& [name, r] : robots_) {
      const PoseStreamReport s = r.stats.report(now, elapsed, params_.stale_after);
      add(name + " rate Hz", number(s.rate_hz, "%.1f"));
      add(name + " latency mean ms", number(1e3 * s.latency_mean_s, "%.3f"));
      add(name + " latency max ms", number(1e3 * s.latency_max_s, "%.3f"));
      add(name + " arrival to publish mean us", number(1e6 * s.handling_mean_s, "%.1f"));
      add(name + " arrival to publish max us", number(1e6 * s.handling_max_s, "%.1f"));
      if (s.stale) stale += " " + name;
    }
    if (!stale.empty()) {
      st.level = diagnostic_msgs::DiagnosticStatus::WARN;
      st.message = "no pose for" + stale;
      if (!unmapped_names_.empty()) {
        st.message += "; Motive streams";
        for (const auto& [n, k] : unmapped_names_) st.message += " '" + n + "'";
      }
    }
  }
  if (frames == last_frames_ && elapsed > 0) {
    st.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    st.message = "no frames from " + st.hardware_id;
  }
  last_frames_ = frames;
  last_report_ = now;
}

}  // namespace mocap
}  // namespace prismbot

PLUGINLIB_EXPORT_CLASS(prismbot::mocap::MocapNodelet, nodelet::Nodelet)
