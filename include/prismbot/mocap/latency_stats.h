// One robot's pose stream between two diagnostics reports: its rate, the
// latency from measurement (mid-exposure) to arrival, and the handling time
// from arrival to publish. ROS-free; the nodelet adds and reports.
#pragma once

namespace prismbot {
namespace mocap {

struct PoseStreamReport {
  double rate_hz = 0;         // poses per second over the period
  double latency_mean_s = 0;  // measurement to arrival
  double latency_max_s = 0;
  double handling_mean_s = 0;  // arrival to publish
  double handling_max_s = 0;
  bool stale = true;  // no pose ever, or none for longer than stale_after
};

class PoseStreamStats {
 public:
  // One published pose: when it arrived (s, wall), how old its measurement
  // was then (s), and how long it took to publish after arrival (s).
  void add(double arrival_s, double latency_s, double handling_s);
  // The period since the last report (elapsed_s long; 0: no rate yet), then a new period.
  PoseStreamReport report(double now_s, double elapsed_s, double stale_after_s);

 private:
  unsigned long poses_ = 0, last_poses_ = 0, n_ = 0;
  double last_arrival_s_ = 0;
  double latency_sum_ = 0, latency_max_ = 0;
  double handling_sum_ = 0, handling_max_ = 0;
};

}  // namespace mocap
}  // namespace prismbot
