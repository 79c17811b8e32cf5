// The simulated robot nodelet's parameters (prismbot/SimBot): the struct's
// initialisers are the defaults, the table names them for rosparam, and
// config/sim_bot.yaml documents them (checked against the table by a test).
#pragma once

#include <cmath>
#include <string>

#include "prismbot/common/param_table.h"
#include "prismbot/common/pose2d.h"

namespace prismbot {
namespace sim {

struct SimBotParams {
  std::string plant_file;  // required
  int seed = 1;
  double speedup = 1.0;  // sim seconds per wall second; 0 = as fast as possible
  bool publish_clock = true;
  double clock_start = 1.0;          // s, sim time at the start (ROS treats 0 as unset)
  Pose2D start{0.3, 0.0, M_PI / 2};  // m, m, rad in the world frame
  std::string world_frame = "world";
  std::string base_frame;  // "": <robot name>/base_link
  bool publish_tf = true;
  // Faster than real time (speedup != 1), wait for the planner's answer to
  // each pose (planner_answer) and apply its command after the solve's own
  // time, so a fast run is honest about the planner's time.
  bool lockstep = true;
  double lockstep_timeout = 0.5;  // s of wall time without an answer: stop waiting (free run)
  // The robot's own senses, as the radio publishes a real one's: imu and
  // battery (the plant file's imu and battery fields).
  bool senses = true;
  double battery_period = 0.1;  // s between battery messages (the radio's default block)
};

const ParamTable& simBotParamTable();

}  // namespace sim
}  // namespace prismbot
