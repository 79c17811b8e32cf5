#include "prismbot/sim/sim_bot_params.h"

namespace prismbot {
namespace sim {

const ParamTable& simBotParamTable() {
  static const SimBotParams d;
  static const ParamTable table("prismbot/SimBot",
                                {
                                    {"plant_file", d.plant_file},
                                    {"seed", d.seed, 0, 1 << 30},
                                    {"speedup", d.speedup, 0.0, 1e4},
                                    {"publish_clock", d.publish_clock},
                                    {"clock_start", d.clock_start, 0.001, 1e9},
                                    {"start_x", d.start.x, -100, 100},
                                    {"start_y", d.start.y, -100, 100},
                                    {"start_yaw", d.start.yaw, -10, 10},
                                    {"world_frame", d.world_frame},
                                    {"base_frame", d.base_frame},
                                    {"publish_tf", d.publish_tf},
                                    {"lockstep", d.lockstep},
                                    {"lockstep_timeout", d.lockstep_timeout, 0.01, 60.0},
                                    {"senses", d.senses},
                                    {"battery_period", d.battery_period, 0.01, 60.0},
                                });
  return table;
}

}  // namespace sim
}  // namespace prismbot
