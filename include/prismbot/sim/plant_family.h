// A plant family: the robots the observations cannot tell apart. A base plant
// file plus a range for each effect no observation pins (config/plant_family.yaml
// documents each); a member draws every ranged parameter uniformly, switches on
// the effect it belongs to, and is solved, so that it too gives the observed
// table back. A draw that cannot (its carry-over or lurch too large for the
// table's spreads) is rejected and counted: the family holds only robots the
// observations allow.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "prismbot/sim/plant_config.h"

namespace prismbot {
namespace sim {

struct ParameterRange {
  std::string name;  // dotted plant-file field, e.g. "latency.mocap"
  double low = 0.0, high = 0.0;
};

struct PlantFamily {
  std::string file;
  std::string base_file;  // resolved path
  PlantConfig base;       // unsolved
  std::vector<ParameterRange> ranges;
  int members = 8;  // default K
  std::uint64_t seed = 1;
};

// Throws YamlError naming the file and field (an unknown parameter name is named
// with the nearest known one).
PlantFamily loadPlantFamily(const std::string& file);

struct FamilyMember {
  PlantConfig plant;           // solved
  std::vector<double> values;  // per range, as drawn
  int rejected = 0;            // draws before this one that did not reproduce the table
};

// Member k (0-based) of the family, deterministic in (family seed, k).
FamilyMember drawMember(const PlantFamily& family, int k);

// Sets a plant parameter by its dotted name; throws std::invalid_argument
// naming the known names when there is no such parameter.
void setPlantParameter(PlantConfig& plant, const std::string& name, double value);
std::vector<std::string> plantParameterNames();

}  // namespace sim
}  // namespace prismbot
