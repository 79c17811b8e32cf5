// A shared floor: robots whose paths cross give way to each other, each from
// what it could know of the others (their motion-capture poses), whatever
// strategy drives it.
//
// The scheme is strict priorities with stopping. A robot predicts itself
// along its own path over `horizon` s (at its own speed while it moves, at
// the cruising speed from standing), and every robot with priority (a lower
// `priority` number) along that robot's shared path (its published plan) at
// cruising speed, or at its velocity from its last poses where it shares
// none. It gives way (its motors stop for that decision) at the first
// predicted conflict, footprints closer than both radii plus `margin`,
// unless standing where it is meets a conflict sooner (it would stand in
// the way: it goes on to clear it). Robots without priority count only
// within `imminent` s, at their own velocity: they give way, but one that
// cannot is not run into.
// Stopping, not swerving: a Prism bot's footprint (6 cm) is the size of its
// planner's whole window, so a swerve that clears another robot is tens of
// times the cross-track error the controller is judged by; a robot that
// waits loses time, not track.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "prismbot/control/strategy.h"

namespace prismbot {
namespace control {

struct YieldParams {
  double horizon = 3.0;         // s of another robot's way predicted
  double imminent = 1.5;        // s: a robot without priority is avoided this near
  double stand_horizon = 10.0;  // s ahead that a robot with priority may reach it standing
  double step = 0.1;            // s between predicted instants
  double margin = 0.015;        // m beyond both footprints' radii
  double cruise_speed =
      0.03;  // m/s robots are predicted at along their paths (itself from standing)
  double standing_speed = 0.004;  // m/s under which another robot counts as standing
  double velocity_window = 0.5;   // s of poses another robot's velocity is estimated over
  double stale_after = 1.0;       // s without a pose: the other robot is taken as standing there
};

void validate(const YieldParams& p);  // throws std::invalid_argument naming the parameter

// Every robot's poses on the floor, as the host hears them (mocap), shared by
// the robots' strategies. Thread-safe: the host writes, planner workers read.
class Floor {
 public:
  struct Robot {
    std::string name;
    double radius = 0.03;  // m, its footprint
    int priority = 0;      // lower gives way less
    // Its path, if it shares it (its published plan): it is then predicted
    // along it at cruising speed, else at its own velocity.
    std::shared_ptr<const Path> path;
  };
  struct Seen {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, world, at `now`
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s (zero: standing or stale)
    double radius = 0.0;
    int priority = 0;
    bool known = false;                // any pose yet
    std::shared_ptr<const Path> path;  // shared: its path
    double path_position = 0.0;        // m along it, nearest its position
  };

  Floor(std::vector<Robot> robots, double velocity_window, double stale_after);
  // Robot i's pose at time t (s): its position.
  void observe(std::size_t i, double t, const Eigen::Vector2d& position);
  // Robot i shares its path (it published it): it is predicted along it.
  void sharePath(std::size_t i, std::shared_ptr<const Path> path);
  // Every robot as seen at `now` (s).
  std::vector<Seen> seen(double now) const;
  std::size_t size() const { return robots_.size(); }
  const Robot& robot(std::size_t i) const { return robots_[i]; }

 private:
  std::vector<Robot> robots_;
  double window_, stale_after_;
  mutable std::mutex mutex_;
  std::vector<std::deque<std::pair<double, Eigen::Vector2d>>> history_;
};

// Why a decision gave way, for the host's counters and logs.
struct GiveWay {
  bool yielded = false;
  std::size_t to = 0;     // the robot given way to
  bool standing = false;  // because it stands in the way (not by priority)
  double in = 0.0;        // s until the predicted conflict
};

// The decision rule alone (tested by itself): robot `self` at `own` on `path`
// (its tracking error's path position) against everyone `seen`.
GiveWay giveWay(std::size_t self, const Eigen::Vector2d& own, double path_position,
                const Path& path, const std::vector<Floor::Seen>& seen, const YieldParams& p);

// Wraps any strategy: a decision that must give way is zeros, else the inner one's.
class YieldingStrategy : public Strategy {
 public:
  YieldingStrategy(std::unique_ptr<Strategy> inner, std::shared_ptr<Floor> floor, std::size_t self,
                   YieldParams params);
  MotorPwm decide(double t, const Pose2D& pose, const TrackingError& error,
                  const Path& path) override;
  void reset() override { inner_->reset(); }
  bool prepareNext() override { return inner_->prepareNext(); }
  bool preparesConcurrently() const override { return inner_->preparesConcurrently(); }
  std::vector<Pose2D> plan() const override;
  std::string name() const override { return inner_->name(); }
  int motors() const override { return inner_->motors(); }
  unsigned long yields() const;  // decisions that gave way

 private:
  std::unique_ptr<Strategy> inner_;
  std::shared_ptr<Floor> floor_;
  std::size_t self_;
  YieldParams params_;
  mutable std::mutex mutex_;
  unsigned long yields_ = 0;
  bool yielding_ = false;
};

}  // namespace control
}  // namespace prismbot
