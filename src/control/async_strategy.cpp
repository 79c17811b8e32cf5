#include "prismbot/control/async_strategy.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

namespace prismbot {
namespace control {
namespace {

// The solves ahead of every planner in this process, at most one per core at
// a time. A planner's worker that finds every core's turn taken skips its
// solve ahead until after its next decision (its values last replan_period,
// and it asks at 3/4 of that: frames to spare). Without it, sixteen robots'
// solves ahead ran together on two cores, each took eight times its 1.3 ms,
// and a robot's next pose came while its own still ran (an overrun).
class AheadGate {
 public:
  AheadGate() : free_(static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) {}
  bool tryEnter() {
    int f = free_.load();
    while (f > 0)
      if (free_.compare_exchange_weak(f, f - 1)) return true;
    return false;
  }
  void leave() { ++free_; }

 private:
  std::atomic<int> free_;
};

AheadGate& aheadGate() {
  static AheadGate gate;
  return gate;
}

}  // namespace

AsyncStrategy::AsyncStrategy(std::unique_ptr<Strategy> inner, ResultCallback on_result)
    : inner_(std::move(inner)), on_result_(std::move(on_result)), worker_([this] { work(); }) {
  if (concurrent_) ahead_ = std::thread([this] { prepareAhead(); });
}

AsyncStrategy::~AsyncStrategy() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  worker_.join();
  if (ahead_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(ahead_mutex_);
      ahead_quit_ = true;
    }
    ahead_wake_.notify_all();
    ahead_.join();
  }
}

void AsyncStrategy::prepareOnce() {
  const auto p0 = std::chrono::steady_clock::now();
  const bool did = inner_->prepareNext();
  const double prepare_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
  aheadGate().leave();
  if (did) {
    std::lock_guard<std::mutex> lock(prepare_stats_mutex_);
    ++prepares_;
    total_prepare_s_ += prepare_s;
    max_prepare_s_ = std::max(max_prepare_s_, prepare_s);
  }
}

void AsyncStrategy::prepareAhead() {
  // The idle class: any thread of the normal class that wakes (a decision,
  // the pose callback, the radio) takes the core at once. Where it cannot be
  // set, the solves ahead run at the normal class (still never in a
  // decision's way but for the core).
  sched_param none{};
  none.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_IDLE, &none);
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(ahead_mutex_);
      ahead_wake_.wait(lock, [this] { return ahead_quit_ || ahead_wanted_.exchange(false); });
      if (ahead_quit_) return;
    }
    if (aheadGate().tryEnter()) prepareOnce();
  }
}

MotorPwm AsyncStrategy::decide(double t, const Pose2D& pose, const TrackingError& error,
                               const Path& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.requests;
  if ((busy_ && !preparing_) || waiting_) {
    ++stats_.overruns;  // a solve for a decision still runs, or a pose already waits
  } else if (preparing_) {
    ++stats_.waits;  // answered when the solve ahead ends
  }
  waiting_ = Request{t, pose, error, &path};
  wake_.notify_one();
  return held_;
}

void AsyncStrategy::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  waiting_.reset();
  held_ = MotorPwm::zeros(inner_->motors());
}

PlannerStats AsyncStrategy::stats() const {
  PlannerStats s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = stats_;
  }
  std::lock_guard<std::mutex> lock(prepare_stats_mutex_);
  s.prepares = prepares_, s.total_prepare_s = total_prepare_s_, s.max_prepare_s = max_prepare_s_;
  return s;
}

void AsyncStrategy::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || waiting_; });
    if (quit_) return;
    const Request r = *waiting_;
    waiting_.reset();
    busy_ = true;
    lock.unlock();
    const auto t0 = std::chrono::steady_clock::now();
    const MotorPwm action = inner_->decide(r.t, r.pose, r.error, *r.path);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<Pose2D> plan = inner_->plan();
    lock.lock();
    busy_ = false;
    ++stats_.solves;
    stats_.last_solve_s = seconds;
    stats_.max_solve_s = std::max(stats_.max_solve_s, seconds);
    stats_.total_solve_s += seconds;
    held_ = action;
    if (on_result_) {
      lock.unlock();  // the callback may take the caller's locks
      on_result_(action, plan, seconds, r.t);
      lock.lock();
    }
    if (concurrent_) {
      ahead_wanted_ = true;  // on the second thread, while the decisions go on
      ahead_wake_.notify_one();
      continue;
    }
    // No pose waiting: the strategy's work for the next decisions (a pose
    // that comes meanwhile waits for it, as for a solve).
    if (!quit_ && !waiting_ && aheadGate().tryEnter()) {
      busy_ = preparing_ = true;
      lock.unlock();
      prepareOnce();
      lock.lock();
      busy_ = preparing_ = false;
    }
  }
}

}  // namespace control
}  // namespace prismbot
