#include "prismbot/control/yielding.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "prismbot/common/checks.h"

namespace prismbot {
namespace control {

void validate(const YieldParams& p) {
  requirePositive(p.horizon, "yield/horizon");
  requirePositive(p.step, "yield/step");
  requirePositive(p.cruise_speed, "yield/cruise_speed");
  requirePositive(p.velocity_window, "yield/velocity_window");
  requirePositive(p.stale_after, "yield/stale_after");
  requirePositive(p.imminent, "yield/imminent");
  requirePositive(p.stand_horizon, "yield/stand_horizon");
  if (!(p.margin >= 0)) throw std::invalid_argument("yield/margin: must be >= 0");
  if (!(p.standing_speed >= 0)) throw std::invalid_argument("yield/standing_speed: must be >= 0");
  if (p.step > p.horizon) throw std::invalid_argument("yield/step: must not exceed yield/horizon");
}

Floor::Floor(std::vector<Robot> robots, double velocity_window, double stale_after)
    : robots_(std::move(robots)),
      window_(velocity_window),
      stale_after_(stale_after),
      history_(robots_.size()) {}

void Floor::sharePath(std::size_t i, std::shared_ptr<const Path> path) {
  std::lock_guard<std::mutex> lock(mutex_);
  robots_.at(i).path = std::move(path);
}

void Floor::observe(std::size_t i, double t, const Eigen::Vector2d& position) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& h = history_.at(i);
  if (!h.empty() && t <= h.back().first) return;  // a repeat or an older frame
  h.emplace_back(t, position);
  while (h.size() > 2 && h[1].first <= t - window_) h.pop_front();
}

std::vector<Floor::Seen> Floor::seen(double now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Seen> out(robots_.size());
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Seen& s = out[i];
    s.radius = robots_[i].radius;
    s.priority = robots_[i].priority;
    const auto& h = history_[i];
    if (h.empty()) continue;
    s.known = true;
    s.position = h.back().second;
    if (robots_[i].path) {
      s.path = robots_[i].path;
      s.path_position = s.path->nearest(s.position).s;
    }
    const double span = h.back().first - h.front().first;
    // A velocity from half a window of poses at least; none from a stale robot.
    if (span >= 0.5 * window_ && now - h.back().first <= stale_after_) {
      s.velocity = (h.back().second - h.front().second) / span;
    }
  }
  return out;
}

namespace {

// Where robot o will be t s from now: along its shared path at cruising
// speed from its own offset (as if it drove on, whether it now stands or
// not: it stands only to give way, and goes on), else at its velocity.
Eigen::Vector2d predicted(const Floor::Seen& o, const Eigen::Vector2d& v, double t,
                          const YieldParams& p) {
  if (o.path == nullptr) return o.position + v * t;
  return o.position + o.path->pointAt(o.path_position + p.cruise_speed * t) -
         o.path->pointAt(o.path_position);
}

}  // namespace

GiveWay giveWay(std::size_t self, const Eigen::Vector2d& own, double path_position,
                const Path& path, const std::vector<Floor::Seen>& seen, const YieldParams& p) {
  const Eigen::Vector2d on_path = path.pointAt(path_position);
  const int steps = static_cast<int>(std::floor(p.horizon / p.step + 1e-9));
  const int far = static_cast<int>(std::floor(p.stand_horizon / p.step + 1e-9));
  const Floor::Seen& me = seen.at(self);
  // Itself going on: its offset from the path carried along the path at its
  // own speed while it moves (as its poses say), at cruising speed from
  // standing.
  const double moving = me.velocity.norm();
  const double speed = moving >= p.standing_speed
                           ? std::clamp(moving, 0.3 * p.cruise_speed, 1.5 * p.cruise_speed)
                           : p.cruise_speed;
  std::vector<Eigen::Vector2d> going(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k)
    going[k] = own + path.pointAt(path_position + speed * k * p.step) - on_path;
  const int soon = std::min(steps, static_cast<int>(p.imminent / p.step + 1e-9));
  // The first predicted conflict going on (go) and standing here (stand)
  // with robots that have priority (strict: the robots' waits follow the
  // priorities, so no two wait for each other), and going on, within
  // `imminent` only, with the others (at their own velocity: they give way,
  // but a robot that cannot is not run into).
  GiveWay go, stand;
  auto earliest = [](GiveWay& g, std::size_t j, bool standing, double t) {
    if (!g.yielded || t < g.in) g = GiveWay{true, j, standing, t};
  };
  for (std::size_t j = 0; j < seen.size(); ++j) {
    const Floor::Seen& o = seen[j];
    if (j == self || !o.known) continue;
    const bool standing = o.velocity.norm() < p.standing_speed;
    const bool first = o.priority < me.priority;
    const Eigen::Vector2d v = standing ? Eigen::Vector2d::Zero() : o.velocity;
    const double reach = me.radius + o.radius + p.margin;
    const double now_apart = (own - o.position).norm();
    // A conflict: nearer than the reach and heading in, or (already near,
    // one perhaps pushed) predicted to stay within a third of the margin of
    // touching, which the robots' own wander closes.
    auto conflict = [&](double apart) {
      return apart < reach && (apart < now_apart || apart < reach - 2.0 * p.margin / 3.0);
    };
    const int last = first ? std::max(steps, far) : soon;
    for (int k = 1; k <= last; ++k) {
      const double t = k * p.step;
      const Eigen::Vector2d there =
          first ? predicted(o, v, t, p) : Eigen::Vector2d(o.position + v * t);
      if (k <= steps && conflict((going[k] - there).norm())) {
        earliest(go, j, standing, t);
        if (!first) break;
      }
      if (first && k <= far && conflict((own - there).norm())) earliest(stand, j, false, t);
    }
  }
  // It stops for a conflict ahead unless standing here meets one sooner (it
  // would stand in the way of a robot with priority: better to go on and
  // clear it).
  if (go.yielded && (!stand.yielded || stand.in > go.in)) return go;
  return GiveWay{};
}

YieldingStrategy::YieldingStrategy(std::unique_ptr<Strategy> inner, std::shared_ptr<Floor> floor,
                                   std::size_t self, YieldParams params)
    : inner_(std::move(inner)), floor_(std::move(floor)), self_(self), params_(params) {
  validate(params_);
  if (!inner_ || !floor_ || self_ >= floor_->size())
    throw std::invalid_argument("yielding: needs a strategy, a floor and a robot on it");
}

MotorPwm YieldingStrategy::decide(double t, const Pose2D& pose, const TrackingError& error,
                                  const Path& path) {
  const GiveWay g = giveWay(self_, Eigen::Vector2d(pose.x, pose.y), error.path_position, path,
                            floor_->seen(t), params_);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    yielding_ = g.yielded;
    if (g.yielded) ++yields_;
  }
  if (g.yielded) return MotorPwm::zeros(inner_->motors());
  return inner_->decide(t, pose, error, path);
}

std::vector<Pose2D> YieldingStrategy::plan() const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (yielding_) return {};  // standing: no plan to show
  }
  return inner_->plan();
}

unsigned long YieldingStrategy::yields() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return yields_;
}

}  // namespace control
}  // namespace prismbot
