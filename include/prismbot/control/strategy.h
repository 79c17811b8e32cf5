// A path-following strategy: from the robot's pose and its tracking error, the
// PWM pair to send. The controller nodelet and the evaluator hold one by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/common/pose2d.h"
#include "prismbot/control/path.h"
#include "prismbot/control/tracking.h"

namespace prismbot {
namespace control {

class Strategy {
 public:
  virtual ~Strategy() = default;
  // t: time of the pose, s. Returns the command to send from now on.
  virtual MotorPwm decide(double t, const Pose2D& pose, const TrackingError& error,
                          const Path& path) = 0;
  virtual void reset() {}
  // Work for the next decisions done between them (the MDP's solve ahead of
  // need); the planner's worker calls it when no pose waits. Returns whether
  // it did any.
  virtual bool prepareNext() { return false; }
  // Whether prepareNext() may run on a thread of its own while decide() runs
  // on another (the planner's worker then never waits for it).
  virtual bool preparesConcurrently() const { return false; }
  // The path the strategy predicts from its last decision (world frame); empty if none.
  virtual std::vector<Pose2D> plan() const { return {}; }
  virtual std::string name() const = 0;
  // The motors of the robot it drives (every command it returns has this many).
  virtual int motors() const = 0;
};

}  // namespace control
}  // namespace prismbot
