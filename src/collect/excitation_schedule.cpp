#include "prismbot/collect/excitation_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace prismbot {
namespace collect {

void validate(const ExcitationParams& p) {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (p.levels.empty()) fail("levels: needs at least one PWM level");
  for (double l : p.levels) {
    if (!std::isfinite(l) || l < 0 || l > 65535) fail("levels: each must be in [0, 65535]");
  }
  if (p.repeats < 1) fail("repeats: must be at least 1");
  if (!std::isfinite(p.step) || p.step <= 0 || p.step > 10) fail("step: must be in (0, 10] s");
  const TrackedArea& a = p.area;
  if (!(a.x_max - a.x_min > 2 * a.margin) || !(a.y_max - a.y_min > 2 * a.margin) || a.margin < 0) {
    fail("area: must be wider and longer than twice its margin");
  }
  if (!(p.return_pwm >= 0 && p.return_pwm <= 65535)) fail("return_pwm: must be in [0, 65535]");
  if (!(p.return_gain >= 0 && std::isfinite(p.return_gain))) fail("return_gain: must be >= 0");
  if (p.return_mode != "steer" && p.return_mode != "seen") {
    fail("return_mode: must be steer or seen, is '" + p.return_mode + "'");
  }
  if (p.motors < kMinMotors || p.motors > kMaxMotors) fail("motors: a Prism bot has 2 to 4");
  for (std::size_t i = 0; i < p.commands.size(); ++i) {
    if (p.commands[i].motors() != p.motors) {
      fail("commands: command " + std::to_string(i + 1) + " (" + p.commands[i].toString() +
           ") is not one PWM for each of the robot's " + std::to_string(p.motors) + " motors");
    }
  }
  if (p.return_mode == "steer" && p.motors != 2) {
    fail("return_mode: steer drives a left and a right motor; a robot of " +
         std::to_string(p.motors) + " motors returns by seen");
  }
  if (!(p.return_facing >= 0 && std::isfinite(p.return_facing))) {
    fail("return_facing: must be >= 0");
  }
  if (p.delay_probes < 0 || p.delay_probes > 100000) fail("delay_probes: must be in [0, 100000]");
}

ExcitationSchedule::ExcitationSchedule(const ExcitationParams& params) : params_(params) {
  validate(params_);
  grid_ = params_.commands.empty() ? levelGrid(params_.levels, params_.motors) : params_.commands;
  std::mt19937_64 rng(params_.seed);
  const std::size_t n = commands();
  counts_.assign(n, 0);
  seen_sum_.assign(n, Eigen::Vector3d::Zero());
  seen_n_.assign(n, 0);
  std::vector<std::size_t> round(n);
  for (int r = 0; r < params_.repeats; ++r) {
    for (std::size_t i = 0; i < n; ++i) round[i] = i;
    std::shuffle(round.begin(), round.end(), rng);
    order_.insert(order_.end(), round.begin(), round.end());
  }
}

MotorPwm ExcitationSchedule::steerToCentre(const Pose2D& pose) const {
  const TrackedArea& a = params_.area;
  const double cx = 0.5 * (a.x_min + a.x_max), cy = 0.5 * (a.y_min + a.y_max);
  const double e = wrapAngle(std::atan2(cy - pose.y, cx - pose.x) - pose.yaw);  // + = turn left
  auto clampPwm = [](double v) {
    return static_cast<unsigned>(std::lround(std::clamp(v, 0.0, 30000.0)));
  };
  return MotorPwm{clampPwm(params_.return_pwm - params_.return_gain * e),
                  clampPwm(params_.return_pwm + params_.return_gain * e)};
}

void ExcitationSchedule::recordStep(const Pose2D& pose) {
  if (last_pose_ && last_pair_ >= 0) {
    const Pose2D d = stepBetween(*last_pose_, pose);
    const std::size_t k = static_cast<std::size_t>(last_pair_);
    seen_sum_[k] += Eigen::Vector3d(d.x, d.y, d.yaw);
    ++seen_n_[k];
  }
  last_pose_ = pose;
}

std::optional<MotorPwm> ExcitationSchedule::bestSeenToCentre(const Pose2D& pose) const {
  const TrackedArea& a = params_.area;
  const double cx = 0.5 * (a.x_min + a.x_max), cy = 0.5 * (a.y_min + a.y_max);
  // The robot's direction of travel from its body axis: that of the fastest
  // step seen (motors that push it sideways make it travel off its axis), so
  // "facing the centre" means travelling towards it.
  double fastest = 0.0, travel = 0.0;
  for (std::size_t k = 0; k < seen_n_.size(); ++k) {
    if (seen_n_[k] == 0) continue;
    const Eigen::Vector3d m = seen_sum_[k] / seen_n_[k];
    if (std::hypot(m.x(), m.y()) > fastest) {
      fastest = std::hypot(m.x(), m.y());
      travel = std::atan2(m.y(), m.x());
    }
  }
  std::optional<MotorPwm> best;
  double best_score = INFINITY;
  for (std::size_t k = 0; k < seen_n_.size(); ++k) {
    if (seen_n_[k] == 0) continue;
    const Eigen::Vector3d m = seen_sum_[k] / seen_n_[k];
    if (std::hypot(m.x(), m.y()) < 0.001) continue;  // m: a pair that hardly moves cannot return
    const Pose2D after = afterStep(pose, m.x(), m.y(), m.z());
    const double facing = wrapAngle(std::atan2(cy - after.y, cx - after.x) - after.yaw - travel);
    const double score =
        std::hypot(cx - after.x, cy - after.y) + params_.return_facing * std::abs(facing);
    if (score < best_score) best_score = score, best = commandPwm(k);
  }
  return best;
}

ExcitationStep ExcitationSchedule::probeStep(ExcitationStep s) {
  // Still, then every motor at the top level: one still-to-moving change and,
  // with the next probe's still step, one moving-to-still change.
  const double top = *std::max_element(params_.levels.begin(), params_.levels.end());
  s.pwm = MotorPwm::zeros(params_.motors);
  if (!probe_still_) {
    for (int m = 0; m < params_.motors; ++m) s.pwm[m] = static_cast<unsigned>(top);
    ++probes_done_;
  }
  probe_still_ = !probe_still_;
  ++probe_steps_;
  s.usable = false;
  s.probe = true;
  return s;
}

ExcitationStep ExcitationSchedule::next(const Pose2D& pose) {
  const TrackedArea& a = params_.area;
  recordStep(pose);
  last_pair_ = -1;
  // Hysteresis: start returning at the margin, stop once twice as far inside.
  const double inside =
      std::min({pose.x - a.x_min, a.x_max - pose.x, pose.y - a.y_min, a.y_max - pose.y});
  if (inside < a.margin) returning_ = true;
  if (returning_ && inside > 2.0 * a.margin) returning_ = false;
  ExcitationStep s;
  s.index = index_++;
  if (done()) {
    s.pwm = MotorPwm::zeros(params_.motors);
    s.usable = false;
    return s;
  }
  if (!returning_ && designDone()) return probeStep(s);
  probe_still_ = true;  // a probe a return cut starts again from standing
  if (returning_) {
    std::optional<MotorPwm> seen;
    if (params_.return_mode == "seen") seen = bestSeenToCentre(pose);
    if (seen) {
      s.pwm = *seen;
    } else if (params_.motors == 2) {
      s.pwm = steerToCentre(pose);
    } else {
      // Nothing seen yet and no left and right to steer by: one grid cell at
      // random, which also teaches the return what each command does.
      s.pwm = commandPwm(order_[(cursor_ + returns_) % order_.size()]);
    }
    s.usable = false;
    ++returns_;
    return s;
  }
  const std::size_t pair = order_[cursor_++];
  ++counts_[pair];
  last_pair_ = static_cast<long>(pair);
  s.pwm = commandPwm(pair);
  s.usable = true;
  return s;
}

}  // namespace collect
}  // namespace prismbot
