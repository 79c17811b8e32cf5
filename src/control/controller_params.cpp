#include "prismbot/control/controller_params.h"

namespace prismbot {
namespace control {

const ParamTable& controllerParamTable() {
  static const ControllerParams d;
  static const ParamTable table("prismbot/Controller",
                                {
                                    {"controller", d.strategy.name},
                                    {"robot_file", d.robot},
                                    {"command_period", d.follower.command_period, 0, 10},
                                    {"stale_timeout", d.follower.stale_timeout, 1e-3, 5},
                                    {"stop_at_end", d.follower.stop_at_end},
                                    {"path_file", d.path_file},
                                    {"path_closed", d.path_closed},
                                    {"figure8_a", d.figure8_a, 1e-3, 100},
                                    {"figure8_b", d.figure8_b, 1e-3, 100},
                                    {"path_spacing", d.path_spacing, 1e-4, 1},
                                    {"path_offset", d.path_offset, -1000, 1000},
                                    {"world_frame", d.world_frame},
                                    {"base_frame", d.base_frame},
                                    {"tick_rate", d.tick_rate, 5, 1000},
                                    {"pose_source", d.pose_source},
                                    {"max_position_sd", d.max_position_sd, 1e-5, 1.0},
                                    {"trail_length", d.trail_length, 0, 1000000},
                                    {"trail_decimation", d.trail_decimation, 1, 1000},
                                    {"diagnostics_period", d.diagnostics_period, 0.1, 60},
                                    {"command_keepalive", d.command_keepalive, 0.005, 0.1},
                                    {"floor_robots", d.floor_robots},
                                    {"floor_radii", d.floor_radii, 1e-3, 1.0},
                                    {"footprint_radius", d.footprint_radius, 1e-3, 1.0},
                                    {"give_way_horizon", d.give_way.horizon, 0.1, 30},
                                    {"give_way_margin", d.give_way.margin, 0, 1},
                                    {"give_way_cruise_speed", d.give_way.cruise_speed, 1e-4, 1},
                                    {"give_way_imminent", d.give_way.imminent, 0.01, 10},
                                },
                                {"diff_drive", "mdp"});
  return table;
}

}  // namespace control
}  // namespace prismbot
