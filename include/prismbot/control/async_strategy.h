// Runs a slow strategy (the MDP planner) on a worker thread, so that the pose
// callback never waits for a solve. decide() hands the newest request to the
// worker and returns at once with the last finished plan's action (held until
// the next solve finishes; zero before the first). When a solve finishes, the
// result callback gets its action and plan, on the worker thread, so the
// caller can send it without waiting for the next pose. A request that arrives
// while a solve is still running is an overrun: it replaces any request still
// waiting (only the newest pose is worth solving) and is counted. When no pose
// waits, the worker does the strategy's work for the next decisions
// (Strategy::prepareNext, the MDP's solve ahead); a pose that comes meanwhile
// waits for it and is counted apart (waits). A strategy that prepares
// concurrently (Strategy::preparesConcurrently: the MDP's solve ahead fills
// values of its own) does it on a second thread instead, after each
// decision, at the idle scheduling class (SCHED_IDLE): a decision never waits
// for it, nor for a core it holds. The solves ahead of all the planners of a
// process run at most one per core at a time: one whose turn is taken waits
// for its next decision.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/control/strategy.h"

namespace prismbot {
namespace control {

struct PlannerStats {
  unsigned long requests = 0, solves = 0, overruns = 0;
  double last_solve_s = 0.0, max_solve_s = 0.0, total_solve_s = 0.0;
  // Work between decisions (Strategy::prepareNext): the times it did some, s spent.
  unsigned long prepares = 0;
  // Poses that came while it did (each answered when it ends; not overruns:
  // none is replaced unless another comes meanwhile).
  unsigned long waits = 0;
  double total_prepare_s = 0.0, max_prepare_s = 0.0;
};

class AsyncStrategy : public Strategy {
 public:
  // solve_seconds: wall time of the solve; pose_time: the t of the decide() it answers.
  using ResultCallback = std::function<void(const MotorPwm& action, const std::vector<Pose2D>& plan,
                                            double solve_seconds, double pose_time)>;
  AsyncStrategy(std::unique_ptr<Strategy> inner, ResultCallback on_result);
  ~AsyncStrategy() override;  // finishes the running solve and stops the worker

  MotorPwm decide(double t, const Pose2D& pose, const TrackingError& error,
                  const Path& path) override;
  void reset() override;  // forget the held action and any waiting request
  std::string name() const override { return inner_->name(); }
  int motors() const override { return inner_->motors(); }
  PlannerStats stats() const;

 private:
  struct Request {
    double t;
    Pose2D pose;
    TrackingError error;
    const Path* path;
  };
  void work();
  void prepareAhead();  // the second thread's loop (concurrent preparation)
  // The strategy's work between decisions, counted; the caller has entered
  // the process's gate for solves ahead, and this leaves it.
  void prepareOnce();

  std::unique_ptr<Strategy> inner_;
  ResultCallback on_result_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Request> waiting_;
  bool busy_ = false, quit_ = false;
  bool preparing_ = false;  // busy with the strategy's work between decisions
  MotorPwm held_ = MotorPwm::zeros(inner_->motors());  // stopped until the first solve
  PlannerStats stats_;
  const bool concurrent_ = inner_->preparesConcurrently();
  // The second thread's: the decisions never wait for a lock it holds (at the
  // idle class it may be held off a core for long): they set the flag and
  // notify without its mutex (a wake lost in the gap is made by the next
  // decision), and its counts are under a mutex of their own.
  std::mutex ahead_mutex_;
  std::condition_variable ahead_wake_;
  std::atomic<bool> ahead_wanted_{false};  // a decision since the last preparation
  std::atomic<bool> ahead_quit_{false};
  mutable std::mutex prepare_stats_mutex_;
  unsigned long prepares_ = 0;  // under prepare_stats_mutex_, as PlannerStats'
  double total_prepare_s_ = 0.0, max_prepare_s_ = 0.0;
  std::thread worker_;  // last: start after everything they use
  std::thread ahead_;   // concurrent_ only
};

}  // namespace control
}  // namespace prismbot
