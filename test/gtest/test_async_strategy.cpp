// The planner's worker thread: decide() never waits for a solve, holds the
// last finished action, counts overruns, and reports each result.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

#include "prismbot/control/async_strategy.h"

using namespace prismbot;
using namespace prismbot::control;

namespace {

// A strategy whose solve waits until the test releases it, returning the
// pose's x as the left PWM, so each result says which request it answered.
class GatedStrategy : public Strategy {
 public:
  MotorPwm decide(double, const Pose2D& pose, const TrackingError&, const Path&) override {
    std::unique_lock<std::mutex> lock(mutex_);
    ++started_;
    changed_.notify_all();
    changed_.wait(lock, [this] { return released_ > 0; });
    --released_;
    return MotorPwm{static_cast<unsigned>(pose.x), 0};
  }
  std::string name() const override { return "gated"; }
  int motors() const override { return 2; }
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++released_;
    changed_.notify_all();
  }
  void waitStarted(int n) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return started_ >= n; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int started_ = 0, released_ = 0;
};

struct Results {
  std::mutex mutex;
  std::condition_variable arrived;
  std::vector<unsigned> actions;
  void add(const MotorPwm& a) {
    std::lock_guard<std::mutex> lock(mutex);
    actions.push_back(a[0]);
    arrived.notify_all();
  }
  void waitFor(std::size_t n) {
    std::unique_lock<std::mutex> lock(mutex);
    arrived.wait(lock, [&] { return actions.size() >= n; });
  }
};

// The fixture: a gated strategy behind the worker, its results collected.
struct GatedPlanner : public ::testing::Test {
  GatedStrategy* inner;
  Results results;
  AsyncStrategy async;
  const Path path = Path::figureEight(0.3, 0.3);
  explicit GatedPlanner(std::unique_ptr<GatedStrategy> gated = std::make_unique<GatedStrategy>())
      : inner(gated.get()),
        async(std::move(gated), [this](const MotorPwm& a, const std::vector<Pose2D>&, double,
                                       double) { results.add(a); }) {}
};

}  // namespace

TEST_F(GatedPlanner, NeverWaitsHoldsTheLastResultAndCountsOverruns) {
  const TrackingError e;

  // While the first solve is held up, decide() still returns at once: zero
  // before any result, and the later requests are overruns.
  EXPECT_EQ(async.decide(0.0, Pose2D{100, 0, 0}, e, path), (MotorPwm{0, 0}));
  inner->waitStarted(1);
  EXPECT_EQ(async.decide(0.1, Pose2D{200, 0, 0}, e, path), (MotorPwm{0, 0}));
  EXPECT_EQ(async.decide(0.2, Pose2D{300, 0, 0}, e, path), (MotorPwm{0, 0}));
  EXPECT_EQ(async.stats().overruns, 2u);

  // The first solve finishes; the next one takes only the newest request (300).
  inner->release();
  results.waitFor(1);
  inner->waitStarted(2);
  inner->release();
  results.waitFor(2);
  EXPECT_EQ(results.actions, (std::vector<unsigned>{100, 300}));
  EXPECT_EQ(async.decide(0.3, Pose2D{400, 0, 0}, e, path), (MotorPwm{300, 0}));  // held
  inner->waitStarted(3);
  inner->release();
  results.waitFor(3);
  const PlannerStats s = async.stats();
  EXPECT_EQ(s.requests, 4u);
  EXPECT_EQ(s.solves, 3u);
  EXPECT_EQ(s.overruns, 2u);
}

TEST_F(GatedPlanner, ResetForgetsTheHeldAction) {
  async.decide(0.0, Pose2D{100, 0, 0}, TrackingError{}, path);
  inner->waitStarted(1);
  inner->release();
  results.waitFor(1);
  async.reset();
  inner->release();  // lets the next solve finish, so the destructor can join
  EXPECT_EQ(async.decide(0.1, Pose2D{200, 0, 0}, TrackingError{}, path), (MotorPwm{0, 0}));
  results.waitFor(2);
}

namespace {

// A strategy that prepares concurrently: its decision answers at once (the
// pose's x as the left PWM), its work between decisions waits until the test
// releases it.
class SlowAheadStrategy : public Strategy {
 public:
  MotorPwm decide(double, const Pose2D& pose, const TrackingError&, const Path&) override {
    return MotorPwm{static_cast<unsigned>(pose.x), 0};
  }
  bool prepareNext() override {
    std::unique_lock<std::mutex> lock(mutex_);
    ++preparing_;
    changed_.notify_all();
    changed_.wait(lock, [this] { return released_; });
    return true;
  }
  bool preparesConcurrently() const override { return true; }
  std::string name() const override { return "slow ahead"; }
  int motors() const override { return 2; }
  void waitPreparing() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return preparing_ > 0; });
  }
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    released_ = true;
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int preparing_ = 0;
  bool released_ = false;
};

}  // namespace

// A strategy that prepares concurrently has it done on a second thread: the
// decisions go on, answered, while its work between them has not ended.
TEST(AsyncStrategy, DecisionsGoOnWhileAConcurrentPreparationRuns) {
  auto slow = std::make_unique<SlowAheadStrategy>();
  SlowAheadStrategy* inner = slow.get();
  Results results;
  const Path path = Path::figureEight(0.3, 0.3);
  {
    AsyncStrategy async(std::move(slow), [&](const MotorPwm& a, const std::vector<Pose2D>&, double,
                                             double) { results.add(a); });
    async.decide(0.0, Pose2D{100, 0, 0}, TrackingError{}, path);
    results.waitFor(1);
    inner->waitPreparing();  // after the first decision, on the second thread; held there
    for (int k = 2; k <= 5; ++k) {
      async.decide(0.1 * k, Pose2D{100.0 * k, 0, 0}, TrackingError{}, path);
      results.waitFor(static_cast<std::size_t>(k));  // answered while it prepares
    }
    const PlannerStats s = async.stats();
    EXPECT_EQ(s.solves, 5u);
    EXPECT_EQ(s.waits, 0u);
    EXPECT_EQ(s.overruns, 0u);
    inner->release();  // so the destructor can join the second thread
  }
  EXPECT_EQ(results.actions, (std::vector<unsigned>{100, 200, 300, 400, 500}));
}
