// The controller nodelet's parameters (prismbot/Controller): the structs'
// initialisers are the defaults, the table names them for rosparam, and
// config/controller.yaml documents them (checked against the table by a test).
// The strategies' own sections (diff_drive/, mdp/) are read by
// strategy_params.h from the strategy's yaml.
#pragma once

#include <string>
#include <vector>

#include "prismbot/common/param_table.h"
#include "prismbot/control/path_follower.h"
#include "prismbot/control/strategy_factory.h"
#include "prismbot/control/yielding.h"

namespace prismbot {
namespace control {

struct ControllerParams {
  StrategyConfig strategy;
  std::string robot;  // the robot file ("": the thesis robot, config/robots/prism_thesis.yaml)
  int motors = 2;     // the robot file's motor count (not a parameter)
  FollowerParams follower;
  std::string path_file;                    // empty: the figure-8 below
  std::string path_closed = "auto";         // auto (the file says), true, false
  double figure8_a = 0.3, figure8_b = 0.3;  // m
  double path_spacing = 0.005;              // m
  std::vector<double> path_offset{0, 0};    // m, added to every path point (robots side by side)
  std::string world_frame = "world";
  std::string base_frame;           // "": <robot name>/base_link
  double tick_rate = 50.0;          // Hz, staleness checks
  int trail_length = 2000;          // poses kept in the trail
  int trail_decimation = 6;         // every n-th pose goes into the trail
  double diagnostics_period = 1.0;  // s between /diagnostics reports
  double command_keepalive = 0.05;  // s: a held command is sent again this often
  // Where the pose comes from: "mocap" (pose, motion capture) or "estimator"
  // (pose_estimate: the pose now, driven through occlusions while its
  // position's standard deviation stays under max_position_sd; above it the
  // estimate is not taken, so the stale rule stops the motors).
  std::string pose_source = "mocap";
  double max_position_sd = 0.003;  // m
  // A shared floor (control/yielding.h): the fleet's robots (namespaces,
  // space-separated, this one among them) in priority order, the first
  // giving way to nobody; "": this robot drives as if alone.
  std::string floor_robots;
  std::vector<double> floor_radii;  // m, each one's footprint ([]: footprint_radius for all)
  double footprint_radius = 0.03;   // m
  YieldParams give_way;
};

const ParamTable& controllerParamTable();

}  // namespace control
}  // namespace prismbot
