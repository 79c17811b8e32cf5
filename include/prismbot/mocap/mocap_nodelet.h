// The OptiTrack listener: NatNet or VRPN in, per robot `pose` and TF out,
// stamped at the measurement (server clock mapped to ROS time). Logic lives
// in the ROS-free clients; this reads parameters, converts axes, publishes.
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <map>
#include <memory>
#include <mutex>

#include "prismbot/common/ros_diagnostics.h"
#include "prismbot/mocap/body_map.h"
#include "prismbot/mocap/latency_stats.h"
#include "prismbot/mocap/mocap_params.h"
#include "prismbot/mocap/natnet_client.h"
#include "prismbot/mocap/vrpn_client.h"

namespace prismbot {
namespace mocap {

class MocapNodelet : public nodelet::Nodelet {
 public:
  ~MocapNodelet() override;

 private:
  struct Robot {
    ros::Publisher pub;
    std::string base_frame;
    PoseStreamStats stats;
  };

  void onInit() override;
  void onPose(const BodyPose& pose);
  void fillDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  StreamCounters& counters();

  MocapParams params_;
  std::unique_ptr<BodyMap> bodies_;
  std::map<std::string, Robot> robots_;
  std::mutex mutex_;
  unsigned long unmapped_ = 0;
  std::map<std::string, unsigned long> unmapped_names_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<NatNetClient> natnet_;
  std::unique_ptr<VrpnClient> vrpn_;
  double last_report_ = 0;
  unsigned long last_frames_ = 0;
  std::unique_ptr<ros_util::DiagnosticsTask> diagnostics_;  // /diagnostics
};

}  // namespace mocap
}  // namespace prismbot
