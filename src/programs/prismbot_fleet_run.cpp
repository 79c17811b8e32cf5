// prismbot_fleet_run: N simulated robots in one process on one clock, each
// with its own plant, path and controller, without ROS; prints one JSON
// document of every robot's tracking, solves and commands, the contacts and
// the CPU used. Its input is a run file (format prismbot-fleet-run/1) that
// scripts/fleet_experiment writes from the fleet file (src/prismbot/fleet/fleet_file.py
// is that file's one reader).
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "prismbot/common/command_line.h"
#include "prismbot/common/yaml_fields.h"
#include "prismbot/control/controller_params.h"
#include "prismbot/eval/fleet_run.h"

namespace {

const char* const kUsage =
    "usage: prismbot_fleet_run RUN_FILE [--alone | --charged]\n"
    "Runs the robots of RUN_FILE (prismbot-fleet-run/1) together in real time on this\n"
    "machine and prints JSON. --alone: each robot by itself instead, as fast as possible,\n"
    "its planner's measured solve times charged on the simulated clock (the evaluator's).\n"
    "--charged: together on one clock, as fast as possible, each solve charged so.\n";

using namespace prismbot;

std::vector<eval::FleetMember> readRun(const std::string& file, eval::FleetRunOptions& options) {
  const YamlField root = YamlField::loadFile(file);
  if (root["format"].asString() != "prismbot-fleet-run/1")
    root["format"].fail("must be prismbot-fleet-run/1");
  options.duration = root["duration"].asDouble(1, 1e5);
  if (root.has("deadline")) options.deadline = root["deadline"].asDouble(1e-4, 1);
  if (root.has("stall_pause")) options.stall_pause = root["stall_pause"].asDouble(0, 1);
  if (root.has("shared_floor")) {
    // The robots give way to each other (control/yielding.h), by their order here.
    const YamlField y = root["shared_floor"];
    control::YieldParams& p = options.yield;
    p.horizon = y.getDouble("horizon", p.horizon, 0.1, 30);
    p.step = y.getDouble("step", p.step, 0.01, 5);
    p.margin = y.getDouble("margin", p.margin, 0, 1);
    p.cruise_speed = y.getDouble("cruise_speed", p.cruise_speed, 1e-4, 1);
    p.standing_speed = y.getDouble("standing_speed", p.standing_speed, 0, 1);
    p.velocity_window = y.getDouble("velocity_window", p.velocity_window, 0.01, 10);
    p.stale_after = y.getDouble("stale_after", p.stale_after, 0.01, 60);
    p.imminent = y.getDouble("imminent", p.imminent, 0.01, 10);
    p.stand_horizon = y.getDouble("stand_horizon", p.stand_horizon, 0.1, 60);
    options.shared_floor = y.getBool("give_way", true);
    y.rejectUnknownKeys();
    control::validate(p);
  }
  sim::SolvedPlants plants;
  std::vector<eval::FleetMember> members;
  const YamlField robots = root["robots"];
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const YamlField r = robots.at(i);
    eval::FleetMember m;
    m.robot = sim::readFleetRobot(r, plants);
    m.strategy.name = r["controller"].asString();
    control::loadStrategyParams(r["params_file"].asString(), m.strategy);
    if (m.strategy.name == "mdp") m.strategy.mdp.model_file = r["model_file"].asString();
    const int motors = m.robot.plant.table.motors();
    if (!control::fitStrategyToMotors(m.strategy, motors)) {
      r["model_file"].fail("a model of a robot of other motors than its plant's " +
                           std::to_string(motors));
    }
    m.follower.command_period = r["command_period"].asDouble(0, 10);
    control::validate(m.follower);
    const std::string path = r["path"].asString();
    // "figure8": the path the controller makes without a path file (its defaults).
    const control::ControllerParams controller;
    const control::Path p =
        path == "figure8" ? control::Path::figureEight(controller.figure8_a, controller.figure8_b)
                          : control::Path::loadFile(path);
    const std::vector<double> off = r["path_offset"].asDoubles();
    if (off.size() != 2) r["path_offset"].fail("must be [x, y]");
    m.path = std::make_shared<const control::Path>(p.shifted(Eigen::Vector2d(off[0], off[1])));
    m.start_delay = r["start_delay"].asDouble(0, 60);
    members.push_back(std::move(m));
  }
  root.rejectUnknownKeys();
  return members;
}

void printMember(const eval::MemberOutcome& m) {
  std::vector<double> s = m.solve_s;
  std::sort(s.begin(), s.end());
  const double median = s.empty() ? 0 : s[s.size() / 2];
  const double worst = s.empty() ? 0 : s.back();
  std::printf(
      "{\"name\": \"%s\", \"rms_cross_track\": %.6g, \"rms_heading\": %.6g, \"progress\": %.6g, "
      "\"mean_speed\": %.6g, \"commands\": %lu, \"command_rate\": %.6g, \"solves\": %lu, "
      "\"overruns\": %lu, \"waits\": %lu, \"median_solve_s\": %.6g, \"max_solve_s\": %.6g, "
      "\"late_actions\": %lu, \"max_late_s\": %.6g, \"planner_s\": %.6g, \"yields\": %lu}",
      m.name.c_str(), m.rms_cross_track, m.rms_heading, m.progress, m.mean_speed, m.commands,
      m.command_rate, m.solves, m.overruns, m.waits, median, worst, m.late_actions,
      m.max_action_delay, m.planner_s, m.yields);
}

void printOutcome(const std::vector<eval::FleetMember>& members, const eval::FleetOutcome& o) {
  std::printf(
      "{\"sim_time\": %.6g, \"wall_time\": %.6g, \"cpu_time\": %.6g, \"max_lag_s\": %.6g, "
      "\"stalls\": %lu, \"stalled_s\": %.6g, \"contact_seconds\": %.6g,\n \"members\": [\n",
      o.sim_time, o.wall_time, o.cpu_time, o.max_lag, o.stalls, o.stalled_s, o.contact_seconds);
  for (std::size_t i = 0; i < o.members.size(); ++i) {
    std::printf("  ");
    printMember(o.members[i]);
    std::printf(i + 1 < o.members.size() ? ",\n" : "\n");
  }
  std::printf(" ],\n \"contacts\": [");
  for (std::size_t i = 0; i < o.contacts.size(); ++i) {
    const sim::Contact& c = o.contacts[i];
    std::printf("%s{\"a\": \"%s\", \"b\": \"%s\", \"t\": %.4f, \"distance\": %.5f}", i ? ", " : "",
                members[c.a].robot.name.c_str(), members[c.b].robot.name.c_str(), c.t, c.distance);
  }
  std::printf("]");
  if (members.size() > 1) {
    std::printf(
        ",\n \"closest\": {\"a\": \"%s\", \"b\": \"%s\", \"distance\": %.5f, "
        "\"clearance\": %.5f, \"t\": %.4f}",
        members[o.closest.a].robot.name.c_str(), members[o.closest.b].robot.name.c_str(),
        o.closest.distance, o.closest.clearance, o.closest.t);
  }
  std::printf("}\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string file;
  bool alone = false, charged = false;
  try {
    prismbot::CommandLine cl(kUsage);
    cl.flag("--alone", [&] { alone = true; })
        .flag("--charged", [&] { charged = true; })
        .positional([&](const std::string& v) {
          if (!file.empty()) throw std::invalid_argument("one run file, not '" + v + "' too");
          file = v;
        });
    if (!cl.parse(argc, argv)) return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << "prismbot_fleet_run: " << e.what() << "\n";
    return 2;
  }
  if (file.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    eval::FleetRunOptions options;
    const std::vector<eval::FleetMember> members = readRun(file, options);
    if (alone && charged) throw std::invalid_argument("--alone or --charged, not both");
    if (!alone) {
      options.real_time = !charged;
      printOutcome(members, eval::runFleet(members, options));
      return 0;
    }
    options.real_time = false;
    std::printf("{\"alone\": [\n");
    for (std::size_t i = 0; i < members.size(); ++i) {
      // Its own start delay kept: the same robot, idle as long, on the same clock.
      const eval::FleetOutcome o = eval::runFleet({members[i]}, options);
      std::printf("  ");
      printMember(o.members.front());
      std::printf(i + 1 < members.size() ? ",\n" : "\n");
      std::fflush(stdout);
    }
    std::printf("]}\n");
  } catch (const std::exception& e) {
    std::cerr << "prismbot_fleet_run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
