#include "prismbot/mocap/latency_stats.h"

#include <algorithm>

namespace prismbot {
namespace mocap {

void PoseStreamStats::add(double arrival_s, double latency_s, double handling_s) {
  ++poses_;
  ++n_;
  last_arrival_s_ = arrival_s;
  latency_sum_ += latency_s;
  latency_max_ = std::max(latency_max_, latency_s);
  handling_sum_ += handling_s;
  handling_max_ = std::max(handling_max_, handling_s);
}

PoseStreamReport PoseStreamStats::report(double now_s, double elapsed_s, double stale_after_s) {
  PoseStreamReport r;
  r.rate_hz = elapsed_s > 0 ? static_cast<double>(poses_ - last_poses_) / elapsed_s : 0;
  if (n_ > 0) {
    r.latency_mean_s = latency_sum_ / static_cast<double>(n_);
    r.handling_mean_s = handling_sum_ / static_cast<double>(n_);
  }
  r.latency_max_s = latency_max_;
  r.handling_max_s = handling_max_;
  r.stale = last_arrival_s_ == 0 || now_s - last_arrival_s_ > stale_after_s;
  last_poses_ = poses_;
  n_ = 0;
  latency_sum_ = latency_max_ = handling_sum_ = handling_max_ = 0;
  return r;
}

}  // namespace mocap
}  // namespace prismbot
