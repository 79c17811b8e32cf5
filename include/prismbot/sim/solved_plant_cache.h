// A plant's solve (its hidden steady table and the check's verdict), kept on
// disk by the plant file's bytes, the effects switched off and the program's
// own build (its executable's time and size: any rebuild solves afresh): the
// solve of a four-motor plant (256 cells) takes a minute; the same file solves
// to the same doubles every time (fixed seeds), so a kept solve is that solve.
// Where: $PRISMBOT_PLANT_CACHE, else $ROS_HOME/prismbot/solved_plants, else
// ~/.ros/prismbot/solved_plants; PRISMBOT_PLANT_CACHE=off keeps nothing.
#pragma once

#include <string>
#include <vector>

#include "prismbot/sim/plant_config.h"

namespace prismbot {
namespace sim {

// The file the solve of (plant file, disabled effects) is kept in; "" when off.
// `disabled` enters the key line by line: a family member gives its drawn values there.
std::string solvedPlantCacheFile(const std::string& plant_file,
                                 const std::vector<std::string>& disabled);
// Fills config.steady and config.solve from the kept solve; false when there is
// none (or it does not fit the table: then it is solved again).
bool readSolvedPlant(const std::string& cache_file, PlantConfig& config);
// Keeps the solve; a failure to write only means the next load solves again.
void writeSolvedPlant(const std::string& cache_file, const PlantConfig& config);

}  // namespace sim
}  // namespace prismbot
