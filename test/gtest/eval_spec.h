// The evaluator tests' episode: the thesis robot (config/plant_default.yaml,
// unsolved: the observation itself) driven by the tuned baseline over a
// part of the figure-8.
#pragma once

#include <string>

#include "prismbot/eval/episode.h"
#include "prismbot/sim/plant_config.h"

namespace prismbot {
namespace test {

inline eval::EpisodeSpec baselineSpec(double laps) {
  eval::EpisodeSpec s;
  s.plant = sim::loadPlantConfig(std::string(PRISMBOT_CONFIG_DIR) + "/plant_default.yaml");
  control::loadStrategyParams(std::string(PRISMBOT_CONFIG_DIR) + "/diff_drive.yaml", s.strategy);
  s.laps = laps;
  return s;
}

}  // namespace test
}  // namespace prismbot
