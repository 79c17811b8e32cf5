#include "prismbot/eval/charged_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace prismbot {
namespace eval {

std::string PlannerTime::describe() const {
  switch (mode) {
    case Mode::kInstant:
      return "instant (not charged)";
    case Mode::kMeasured:
      return "measured (each solve's wall time)";
    case Mode::kBudget: {
      char text[64];
      std::snprintf(text, sizeof text, "%.3f ms per solve", budget * 1e3);
      return text;
    }
  }
  return "";
}

PlannerTime parsePlannerTime(const std::string& text) {
  PlannerTime t;
  if (text == "measured") return t;
  char* end = nullptr;
  const double s = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(s) || s < 0 || s > 10) {
    throw std::invalid_argument("--planner-time: '" + text +
                                "' is neither 'measured' nor seconds in [0, 10]");
  }
  t.mode = s == 0 ? PlannerTime::Mode::kInstant : PlannerTime::Mode::kBudget;
  t.budget = s;
  return t;
}

ChargedPlanner::ChargedPlanner(std::unique_ptr<control::Strategy> inner, const PlannerTime& time)
    : inner_(std::move(inner)), time_(time) {
  if (!inner_) throw std::invalid_argument("charged planner: no strategy");
  held_ = MotorPwm::zeros(inner_->motors());
}

MotorPwm ChargedPlanner::solve(const Request& r, double start) {
  const auto t0 = std::chrono::steady_clock::now();
  const MotorPwm action = inner_->decide(r.t, r.pose, r.error, *r.path);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++timing_.solves;
  timing_.solve_s.push_back(wall);
  const double charge = time_.mode == PlannerTime::Mode::kMeasured
                            ? wall
                            : (time_.mode == PlannerTime::Mode::kBudget ? time_.budget : 0.0);
  timing_.charged_s += charge;
  // The worker's work for the next decisions, right after (AsyncStrategy
  // does it when no pose waits, or on its second thread): charged as the
  // worker's busy time (unless on its own thread), not to this action.
  const auto p0 = std::chrono::steady_clock::now();
  double prepare = 0.0;
  if (inner_->prepareNext()) {
    prepare = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
    ++timing_.prepares;
    timing_.prepare_s.push_back(prepare);
  }
  // When the action is sent, and when the worker is free. A budget is the
  // time from the asking to the action (the fleet's deadline): a pose that
  // waited for a solve ahead has it from its asking (or from when its own
  // decision ends, if later), and the worker is free when its measured work
  // ends, as on the live worker.
  // A strategy that prepares on a thread of its own (AsyncStrategy's second
  // thread) keeps the worker free meanwhile.
  const double busy = inner_->preparesConcurrently() ? 0.0 : prepare;
  double at = start + charge;
  free_at_ = start + std::max(charge, wall + busy);
  if (time_.mode == PlannerTime::Mode::kBudget && r.behind_ahead) {
    at = std::max(r.asked + charge, start + wall);
    free_at_ = start + wall + busy;
  }
  if (time_.mode == PlannerTime::Mode::kInstant) free_at_ = start;
  if (time_.mode != PlannerTime::Mode::kInstant) running_ = std::make_pair(at, action);
  return action;
}

MotorPwm ChargedPlanner::decide(double t, const Pose2D& pose, const control::TrackingError& error,
                                const control::Path& path) {
  Request r{t, pose, error, &path, now_};
  if (time_.mode == PlannerTime::Mode::kInstant) return held_ = solve(r, now_);
  if (running_ || waiting_) {
    ++timing_.overruns;
    if (waiting_) ++timing_.dropped;
    waiting_ = r;
    return held_;
  }
  if (now_ < free_at_) {  // the worker's solve ahead: this pose waits for it
    ++timing_.waits;
    r.behind_ahead = true;
    waiting_ = r;
    return held_;
  }
  solve(r, now_);
  return held_;
}

std::vector<std::pair<double, MotorPwm>> ChargedPlanner::due(double now) {
  std::vector<std::pair<double, MotorPwm>> out;
  for (;;) {
    if (running_ && running_->first <= now) {
      out.push_back(*running_);
      held_ = running_->second;
      running_.reset();
    } else if (!running_ && waiting_ && free_at_ <= now) {
      const Request r = *waiting_;
      waiting_.reset();
      solve(r, free_at_);  // the worker takes the newest waiting pose as soon as it is free
    } else {
      return out;
    }
  }
}

void ChargedPlanner::reset() {
  waiting_.reset();
  held_ = MotorPwm::zeros(inner_->motors());  // as AsyncStrategy::reset
}

}  // namespace eval
}  // namespace prismbot
