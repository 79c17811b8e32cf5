// The planner's solve time, charged in simulated time. The live controller
// runs a planner on a worker thread (control/async_strategy.h): each pose is
// answered at once with the last finished action, a solve starts when the
// planner is free, and its action is sent when the solve ends; a pose that
// comes while a solve runs is an overrun, waits, and is replaced by a newer
// one (dropped). ChargedPlanner does the same on the evaluator's clock: a
// solve started at host time `now` sends its action at now + its charge (the
// solve's measured wall time on this machine, or a stated budget), and the
// newest waiting pose is solved from then on. The work a strategy does
// between decisions (Strategy::prepareNext, the MDP's solve ahead) keeps the
// worker busy for its measured time after each solve, as on the worker.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/control/strategy.h"

namespace prismbot {
namespace eval {

struct PlannerTime {
  enum class Mode { kInstant, kMeasured, kBudget };
  Mode mode = Mode::kMeasured;
  double budget = 0.0;  // s per solve (kBudget)
  std::string describe() const;
};
// "measured", "0" (instant: the command at the pose's own instant, the old
// evaluator), or a budget in seconds per solve. Throws std::invalid_argument.
PlannerTime parsePlannerTime(const std::string& text);

struct PlannerTiming {
  unsigned long solves = 0;
  unsigned long overruns = 0;   // poses that came while a solve ran or a pose waited
  unsigned long dropped = 0;    // waiting poses replaced by a newer one, never solved
  std::vector<double> solve_s;  // measured wall time of each solve, s
  double charged_s = 0.0;       // simulated time charged, summed
  // Work between decisions (Strategy::prepareNext): the times it did some,
  // and each one's measured wall time, s (the worker busy, no action sent).
  unsigned long prepares = 0;
  std::vector<double> prepare_s;
  unsigned long waits = 0;  // poses that came while it ran (solved when it ends)
};

class ChargedPlanner : public control::Strategy {
 public:
  ChargedPlanner(std::unique_ptr<control::Strategy> inner, const PlannerTime& time);
  // The host clock at the next decide() (decide's t is the pose's exposure time).
  void setNow(double now) { now_ = now; }
  // Answers with the held action (the solve's own action when the time is instant).
  MotorPwm decide(double t, const Pose2D& pose, const control::TrackingError& error,
                  const control::Path& path) override;
  // The solves finished by `now`: when each action is sent, and the action.
  std::vector<std::pair<double, MotorPwm>> due(double now);
  void reset() override;
  std::vector<Pose2D> plan() const override { return inner_->plan(); }
  std::string name() const override { return inner_->name(); }
  int motors() const override { return inner_->motors(); }
  const PlannerTiming& timing() const { return timing_; }
  const control::Strategy& inner() const { return *inner_; }

 private:
  struct Request {
    double t;
    Pose2D pose;
    control::TrackingError error;
    const control::Path* path;
    double asked = 0.0;         // host time of the decide() that made it
    bool behind_ahead = false;  // it waited for a solve ahead, not for a solve of its own
  };
  // Solves r, starting at host time `start`; returns its action.
  MotorPwm solve(const Request& r, double start);

  std::unique_ptr<control::Strategy> inner_;
  PlannerTime time_;
  double now_ = 0.0;
  MotorPwm held_;                                       // stopped until the first solve
  std::optional<std::pair<double, MotorPwm>> running_;  // ends at, action
  std::optional<Request> waiting_;
  double free_at_ = 0.0;  // host time the worker is free (its work for the next decisions done)
  PlannerTiming timing_;
};

}  // namespace eval
}  // namespace prismbot
