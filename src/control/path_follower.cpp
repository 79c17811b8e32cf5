#include "prismbot/control/path_follower.h"

#include <stdexcept>
#include <string>

namespace prismbot {
namespace control {

void validate(const FollowerParams& p) {
  if (!std::isfinite(p.command_period) || p.command_period < 0.0) {
    throw std::invalid_argument("command_period: must be >= 0 s (0 = a command at every pose)");
  }
  if (!std::isfinite(p.stale_timeout) || p.stale_timeout <= 0.0 || p.stale_timeout > 5.0) {
    throw std::invalid_argument("stale_timeout: must be in (0, 5] s");
  }
}

PathFollower::PathFollower(const Path& path, std::unique_ptr<Strategy> strategy,
                           const FollowerParams& params)
    : path_(path), strategy_(std::move(strategy)), params_(params), tracker_(path) {
  validate(params_);
  if (!strategy_) throw std::invalid_argument("controller: no strategy");
}

FollowerOutput PathFollower::onPose(double stamp, double now, const Pose2D& pose) {
  FollowerOutput out;
  if (!isFinite(pose) || !std::isfinite(stamp)) {
    ++rejected_;
    stopped_ = true;
    out.command = MotorPwm::zeros(strategy_->motors());
    return out;
  }
  if (last_stamp_ && stamp <= *last_stamp_) return out;  // old or repeated frame
  last_stamp_ = stamp;
  out.accepted = true;
  out.tracking = tracker_.update(pose);
  if (out.tracking.finished && params_.stop_at_end) {
    stopped_ = true;
    out.command = MotorPwm::zeros(strategy_->motors());
    return out;
  }
  if (params_.command_period <= 0.0 || stopped_ || now >= next_command_) {
    out.command = strategy_->decide(stamp, pose, out.tracking, path_);
    out.decided = true;
    // Hold on a fixed grid so the period does not drift with pose arrival times.
    if (params_.command_period > 0.0) {
      next_command_ =
          std::max(next_command_ + params_.command_period, now + 0.5 * params_.command_period);
      if (stopped_) next_command_ = now + params_.command_period;
    }
    stopped_ = false;
  }
  return out;
}

std::optional<MotorPwm> PathFollower::onTick(double now) {
  const bool stale = !last_stamp_ || now - *last_stamp_ > params_.stale_timeout;
  if (!stale) return std::nullopt;
  stopped_ = true;
  return MotorPwm::zeros(strategy_->motors());
}

}  // namespace control
}  // namespace prismbot
