#include "prismbot/eval/fleet_run.h"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "prismbot/control/async_strategy.h"
#include "prismbot/control/tracking.h"
#include "prismbot/eval/charged_planner.h"
#include "prismbot/sim/fleet_sim.h"

namespace prismbot {
namespace eval {
namespace {

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Actions a worker finished and the main loop has not sent yet.
struct Mailbox {
  struct Letter {
    MotorPwm action;
    double pose_time;
    double solve_s;
  };
  std::mutex mutex;
  std::vector<Letter> letters;
  std::atomic<bool> full{false};
};

// One robot of the run: its controller and what it measured (its rig is the FleetSim's).
struct Runner {
  const FleetMember* member = nullptr;
  // Before the follower: its worker writes here until the follower is gone.
  std::unique_ptr<Mailbox> mailbox = std::make_unique<Mailbox>();
  std::size_t index = 0;  // in the FleetSim
  std::unique_ptr<control::PathFollower> follower;
  control::AsyncStrategy* async = nullptr;        // owned by the follower (real time)
  ChargedPlanner* charged = nullptr;              // owned by the follower (charged)
  control::YieldingStrategy* yielding = nullptr;  // shared floor: owned by the follower
  control::Rms cte, heading;
  MemberOutcome out;
  // Real time: the host time of each solve request not yet answered (by the
  // pose's stamp), and the answered actions waiting for their deadline.
  std::deque<std::pair<double, double>> requests;  // stamp, host time of the request
  std::deque<std::pair<double, MotorPwm>> ready;   // deadline, action
  double next_tick = 0.0;
  bool active = false, done = false;
};

void send(sim::FleetSim& fleet, Runner& r, double now, const MotorPwm& pwm) {
  fleet.sendCommand(r.index, now, pwm);
  ++r.out.commands;
}

}  // namespace

FleetOutcome runFleet(const std::vector<FleetMember>& members, const FleetRunOptions& options) {
  std::vector<sim::FleetRobot> robots;
  for (const FleetMember& m : members) robots.push_back(m.robot);
  sim::FleetSim fleet(robots, options.contact_period);  // throws for none, or mixed steps
  const double dt = fleet.physicsDt();
  std::shared_ptr<control::Floor> floor;
  if (options.shared_floor) {
    std::vector<control::Floor::Robot> on_floor;
    for (std::size_t i = 0; i < members.size(); ++i) {
      // Each robot's path shared, as the fleet file gives every robot's.
      on_floor.push_back({members[i].robot.name, members[i].robot.footprint_radius,
                          static_cast<int>(i), members[i].path});
    }
    floor = std::make_shared<control::Floor>(on_floor, options.yield.velocity_window,
                                             options.yield.stale_after);
  }
  std::vector<Runner> runners(members.size());
  for (std::size_t i = 0; i < members.size(); ++i) {
    const FleetMember& m = members[i];
    Runner& r = runners[i];
    r.member = &m;
    r.index = i;
    r.out.name = m.robot.name;
    std::unique_ptr<control::Strategy> strategy = control::makeStrategy(m.strategy);
    if (floor) {
      // Inside the planner's worker or charge: giving way is a decision like any other.
      auto y =
          std::make_unique<control::YieldingStrategy>(std::move(strategy), floor, i, options.yield);
      r.yielding = y.get();
      strategy = std::move(y);
    }
    if (control::plansAsynchronously(m.strategy.name)) {
      if (options.real_time) {
        Mailbox* box = r.mailbox.get();
        auto async = std::make_unique<control::AsyncStrategy>(
            std::move(strategy), [box](const MotorPwm& action, const std::vector<Pose2D>&,
                                       double solve_s, double pose_time) {
              std::lock_guard<std::mutex> lock(box->mutex);
              box->letters.push_back({action, pose_time, solve_s});
              box->full = true;
            });
        r.async = async.get();
        strategy = std::move(async);
      } else {
        PlannerTime budget;
        budget.mode = PlannerTime::Mode::kBudget;
        budget.budget = options.deadline;
        auto charged = std::make_unique<ChargedPlanner>(std::move(strategy), budget);
        r.charged = charged.get();
        strategy = std::move(charged);
      }
    }
    r.follower = std::make_unique<control::PathFollower>(*m.path, std::move(strategy), m.follower);
  }

  double end = 0.0;
  for (const FleetMember& m : members) end = std::max(end, m.start_delay + options.duration);
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  auto wall0 = started;  // the wall time of simulated time 0, later by every pause
  const double cpu0 = cpuSeconds();
  FleetOutcome outcome;
  double now = 0.0;
  while (now < end) {
    fleet.step();
    now = fleet.time();
    if (floor) {
      // One motion capture for the whole floor: every robot's poses, as its host hears them.
      for (const Runner& r : runners) {
        for (const sim::MocapSample& f : fleet.frames(r.index))
          floor->observe(r.index, f.stamp, Eigen::Vector2d(f.pose.x, f.pose.y));
      }
    }
    for (Runner& r : runners) {
      const std::vector<sim::MocapSample>& frames = fleet.frames(r.index);
      const FleetMember& m = *r.member;
      if (r.done) continue;
      if (!r.active) {
        if (now < m.start_delay) continue;
        r.active = true;
        r.next_tick = now;
      }
      if (now >= m.start_delay + options.duration) {
        // Its time is up: the motors stop, and nothing more is counted.
        r.done = true;
        send(fleet, r, now, MotorPwm::zeros(m.robot.plant.table.motors()));
        continue;
      }
      if (r.async) {
        if (r.mailbox->full) {
          std::vector<Mailbox::Letter> letters;
          {
            std::lock_guard<std::mutex> lock(r.mailbox->mutex);
            letters.swap(r.mailbox->letters);
            r.mailbox->full = false;
          }
          for (const Mailbox::Letter& l : letters) {
            r.out.solve_s.push_back(l.solve_s);
            // Requests replaced before a solve took them (overruns) get no answer.
            while (!r.requests.empty() && r.requests.front().first < l.pose_time)
              r.requests.pop_front();
            if (r.requests.empty()) continue;
            const double deadline = r.requests.front().second + options.deadline;
            r.requests.pop_front();
            // On time: in hand by the first step at or after its deadline.
            if (now >= deadline + dt - 1e-9) {
              ++r.out.late_actions;  // it missed its deadline: sent as it comes
              r.out.max_action_delay = std::max(r.out.max_action_delay, now - deadline);
              if (!r.follower->stopped()) send(fleet, r, now, l.action);
            } else {
              r.ready.emplace_back(deadline, l.action);
            }
          }
        }
        while (!r.ready.empty() && r.ready.front().first <= now) {
          if (!r.follower->stopped()) send(fleet, r, r.ready.front().first, r.ready.front().second);
          r.ready.pop_front();
        }
      }
      if (r.charged) {
        for (const auto& [at, action] : r.charged->due(now)) {
          if (!r.follower->stopped()) send(fleet, r, at, action);
        }
        r.charged->setNow(now);
      }
      for (const sim::MocapSample& f : frames) {
        const control::FollowerOutput o = r.follower->onPose(f.stamp, now, f.pose);
        if (o.decided && r.async) r.requests.emplace_back(f.stamp, now);
        if (o.command) send(fleet, r, now, *o.command);
        if (!o.accepted) continue;
        r.cte.add(o.tracking.cross_track);
        r.heading.add(o.tracking.heading);
        r.out.progress = o.tracking.progress;
      }
      if (now >= r.next_tick) {
        if (const auto stop = r.follower->onTick(now)) send(fleet, r, now, *stop);
        r.next_tick += options.tick_period;
      }
    }
    if (options.real_time) {
      double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
      outcome.max_lag = std::max(outcome.max_lag, wall - now);
      if (options.stall_pause > 0 && wall - now > options.stall_pause) {
        ++outcome.stalls;
        outcome.stalled_s += wall - now;
        wall0 +=
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wall - now));
        wall = now;
      }
      // Never ahead of the wall clock: a deadline on the simulated clock is
      // then never met before it is met on the wall clock.
      if (now > wall)
        std::this_thread::sleep_until(wall0 + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(now)));
    }
  }
  outcome.wall_time = std::chrono::duration<double>(Clock::now() - started).count();
  outcome.cpu_time = cpuSeconds() - cpu0;
  outcome.sim_time = now;
  for (Runner& r : runners) {
    MemberOutcome& o = r.out;
    o.rms_cross_track = r.cte.value();
    o.rms_heading = r.heading.value();
    o.mean_speed = o.progress / options.duration;
    o.command_rate = static_cast<double>(o.commands) / options.duration;
    if (r.yielding) o.yields = r.yielding->yields();
    if (r.async) {
      const control::PlannerStats s = r.async->stats();
      o.solves = s.solves;
      o.overruns = s.overruns;
      o.waits = s.waits;
      o.planner_s = s.total_solve_s + s.total_prepare_s;
    }
    if (r.charged) {
      const PlannerTiming& t = r.charged->timing();
      o.solves = t.solves;
      o.overruns = t.overruns;
      o.waits = t.waits;
      o.solve_s = t.solve_s;
      for (double x : t.solve_s) o.planner_s += x;
      for (double x : t.prepare_s) o.planner_s += x;
    }
    outcome.members.push_back(o);
  }
  outcome.contacts = fleet.contacts().contacts();
  outcome.closest = fleet.contacts().closest();
  outcome.contact_seconds = fleet.contacts().contactSeconds();
  return outcome;
}

}  // namespace eval
}  // namespace prismbot
