#include "prismbot/eval/charged_planner.h"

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
  if (time_.mode != PlannerTime::Mode::kInstant) running_ = std::make_pair(start + charge, action);
  return action;
}

MotorPwm ChargedPlanner::decide(double t, const Pose2D& pose, const control::TrackingError& error,
                                const control::Path& path) {
  const Request r{t, pose, error, &path};
  if (time_.mode == PlannerTime::Mode::kInstant) return held_ = solve(r, now_);
  if (running_ || waiting_) {
    ++timing_.overruns;
    if (waiting_) ++timing_.dropped;
    waiting_ = r;
    return held_;
  }
  solve(r, now_);
  return held_;
}

std::vector<std::pair<double, MotorPwm>> ChargedPlanner::due(double now) {
  std::vector<std::pair<double, MotorPwm>> out;
  while (running_ && running_->first <= now) {
    out.push_back(*running_);
    held_ = running_->second;
    const double end = running_->first;
    running_.reset();
    if (waiting_) {
      const Request r = *waiting_;
      waiting_.reset();
      solve(r, end);  // the worker takes the newest waiting pose as soon as it is free
    }
  }
  return out;
}

void ChargedPlanner::reset() {
  waiting_.reset();
  held_ = MotorPwm::zeros(inner_->motors());  // as AsyncStrategy::reset
}

}  // namespace eval
}  // namespace prismbot
