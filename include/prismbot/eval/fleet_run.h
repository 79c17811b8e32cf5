// Many simulated robots in one process on one clock, each with its own plant,
// path and controller, no ROS: the fleet experiment's engine.
//
// In real time (the fleet's claim) the simulated clock is held to the wall
// clock and every planner runs on its own worker thread as the live controller
// runs it (control/async_strategy.h): all the robots' planners compete for
// this machine's cores. Each action reaches its robot a fixed deadline after
// its request (FleetRunOptions::deadline); an action not ready by then is late,
// counted, and sent when it comes. Charged (the same robot alone, faster than
// real time) the evaluator's ChargedPlanner charges every solve the same
// deadline on the simulated clock. So a robot's commands, and its run, are the
// same alone and in the fleet exactly when the fleet keeps every deadline.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "prismbot/control/path.h"
#include "prismbot/control/path_follower.h"
#include "prismbot/control/strategy_factory.h"
#include "prismbot/control/yielding.h"
#include "prismbot/sim/fleet_sim.h"

namespace prismbot {
namespace eval {

struct FleetMember {
  sim::FleetRobot robot;  // name, plant, seed, start, footprint
  control::StrategyConfig strategy;
  control::FollowerParams follower;
  std::shared_ptr<const control::Path> path;  // world frame, its offset applied
  // s after the run's start that the controller starts: staggers the fleet's
  // command grids so that not every planner solves at the same instant.
  double start_delay = 0.0;
};

struct FleetRunOptions {
  double duration = 60.0;        // s each robot is driven, from its own start
  bool real_time = true;         // false: as fast as possible, solves charged (ChargedPlanner)
  double tick_period = 0.02;     // s, the followers' staleness check
  double contact_period = 0.01;  // s between contact checks
  // s from a solve's request to its action reaching the robot: a fixed latency,
  // so that the same robot sees the same commands alone and in a fleet as long
  // as every solve is ready in time. One 120 Hz frame: the planner's bar.
  double deadline = 1.0 / 120.0;
  // Real time: s the simulated clock may fall behind the wall clock before
  // the world pauses for as long (the simulator's own thread was held off
  // its core, or the whole host stalled). Catching up instead delivers the
  // frames missed in a burst, poses that no motion capture would send so,
  // which a planner cannot take one by one. 0: never pause (catch up).
  double stall_pause = 0.002;
  // A shared floor (control/yielding.h): every robot gives way by the
  // members' order (the first has priority over all), from every robot's
  // motion-capture poses. false: each robot drives as if alone.
  bool shared_floor = false;
  control::YieldParams yield;
};

struct MemberOutcome {
  std::string name;
  double rms_cross_track = 0.0;  // m
  double rms_heading = 0.0;      // rad
  double progress = 0.0;         // m along the path
  double mean_speed = 0.0;       // m/s along the path
  unsigned long commands = 0;    // commands sent to the robot
  double command_rate = 0.0;     // Hz: commands / duration
  unsigned long solves = 0, overruns = 0;
  unsigned long waits = 0;      // poses that waited for a solve ahead (not overruns)
  std::vector<double> solve_s;  // wall time of each solve, s
  // s of planner work, summed: every decision's solve and every solve ahead
  // (so over the poses, the planner's cost per pose, amortised).
  double planner_s = 0.0;
  unsigned long yields = 0;        // shared floor: decisions that gave way
  unsigned long late_actions = 0;  // real time: solves that missed their deadline
  double max_action_delay = 0.0;   // s the latest of them came after its deadline
};

struct FleetOutcome {
  std::vector<MemberOutcome> members;
  std::vector<sim::Contact> contacts;
  sim::PairApproach closest;   // the pair of smallest clearance
  double contact_seconds = 0;  // summed over pairs
  double sim_time = 0.0;       // s
  double wall_time = 0.0;      // s
  double cpu_time = 0.0;       // s of CPU (user + system) the process used meanwhile
  double max_lag = 0.0;        // s the simulated clock fell behind the wall clock (real time)
  unsigned long stalls = 0;    // times the world paused for a stall (stall_pause)
  double stalled_s = 0.0;      // s it paused, summed
};

// Throws std::invalid_argument for members whose plants step differently.
FleetOutcome runFleet(const std::vector<FleetMember>& members, const FleetRunOptions& options);

}  // namespace eval
}  // namespace prismbot
