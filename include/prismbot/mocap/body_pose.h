// What both streams deliver: one rigid body's pose in Motive's axes, stamped
// in the local clock (see ClockMapper), plus the figures diagnostics report.
#pragma once

#include <array>
#include <atomic>
#include <deque>
#include <functional>
#include <string>
#include <utility>

namespace prismbot {
namespace mocap {

struct BodyPose {
  std::string name;  // the rigid body's name in Motive ("" if not known yet)
  int id = -1;       // NatNet id (-1 for VRPN)
  std::array<double, 3> position{{0, 0, 0}};        // m, the stream's axes
  std::array<double, 4> orientation{{0, 0, 0, 1}};  // x, y, z, w
  double stamp_s = 0;                               // the measurement time in the local clock, s
  double latency_s = 0;                             // measurement to arrival here, s
  double arrival_s = 0;                             // local clock, s
};
using PoseSink = std::function<void(const BodyPose&)>;

struct StreamCounters {
  std::atomic<unsigned long> datagrams{0}, frames{0}, poses{0}, untracked{0}, malformed{0},
      not_ready{0}, reconnects{0}, degenerate{0}, foreign{0};
};

// Finite position, a quaternion of norm near 1 and a stamp ROS time can hold:
// a pose that may be published. A NaN, a zeroed quaternion (a tracker's
// fault) or a wrapped exposure time is counted instead
// (StreamCounters::degenerate) and never published.
bool plausible(const BodyPose& p);

// Maps a server clock onto the local one. The offset is the smallest
// (arrival - server send time) seen in the last window: the least-delayed
// message bounds the network delay from above, and queueing only adds.
class ClockMapper {
 public:
  explicit ClockMapper(double window_s = 10.0) : window_s_(window_s) {}
  void observe(double server_send_s, double arrival_s);
  bool ready() const { return !samples_.empty(); }
  double offset() const { return samples_.empty() ? 0 : samples_.front().second; }
  double toLocal(double server_s) const { return server_s + offset(); }

 private:
  double window_s_;
  std::deque<std::pair<double, double>> samples_;  // (arrival, offset), offsets increasing
};

// Motive streams Y-up by default; REP 103 world frames are Z-up:
// (x, y, z) -> (x, -z, y), for the position and the quaternion's vector part.
void yUpToZUp(BodyPose& p);

// Turns the body frame about its own z axis by -yaw_offset (rad): a rigid body
// whose x axis is yaw_offset left of the robot's forward (a rig calibration's
// finding, scripts/calibrate_body) then reports the robot's heading. Z-up poses.
void removeYawOffset(BodyPose& p, double yaw_offset);

}  // namespace mocap
}  // namespace prismbot
