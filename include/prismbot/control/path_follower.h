// The controller's core, free of ROS: tracks the pose along the path, asks the
// strategy for a command at each pose (or once per command period), and stops
// the motors when the pose is stale, non-finite or missing.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/control/strategy.h"
#include "prismbot/control/tracking.h"

namespace prismbot {
namespace control {

struct FollowerParams {
  double command_period = 0.0;  // s; 0 = a new command at every pose
  double stale_timeout = 0.2;   // s without a fresh pose before the motors stop
  bool stop_at_end = true;      // zero command once an open path is finished
};

void validate(const FollowerParams& p);  // throws std::invalid_argument naming the parameter

struct FollowerOutput {
  std::optional<MotorPwm> command;  // set when a command is due
  bool accepted = false;            // the pose was new and valid; tracking is set
  bool decided = false;             // the strategy was asked (command is its answer)
  TrackingError tracking;
};

class PathFollower {
 public:
  PathFollower(const Path& path, std::unique_ptr<Strategy> strategy, const FollowerParams& params);

  // stamp: when the pose was measured; now: the controller's clock (same time base), s.
  // A non-finite pose is rejected and stops the motors; an old frame is ignored.
  FollowerOutput onPose(double stamp, double now, const Pose2D& pose);
  // Called periodically: returns a zero command while the pose is stale or missing.
  std::optional<MotorPwm> onTick(double now);

  bool stopped() const { return stopped_; }
  unsigned rejectedPoses() const { return rejected_; }
  const PathTracker& tracker() const { return tracker_; }
  Strategy& strategy() { return *strategy_; }

 private:
  const Path& path_;
  std::unique_ptr<Strategy> strategy_;
  FollowerParams params_;
  PathTracker tracker_;
  std::optional<double> last_stamp_;
  double next_command_ = -INFINITY;
  bool stopped_ = true;
  unsigned rejected_ = 0;
};

}  // namespace control
}  // namespace prismbot
