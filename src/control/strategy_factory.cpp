#include "prismbot/control/strategy_factory.h"

#include <stdexcept>

#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace control {

std::unique_ptr<Strategy> makeStrategy(const StrategyConfig& config) {
  if (config.name == "diff_drive") return std::make_unique<DiffDriveStrategy>(config.diff_drive);
  throw std::invalid_argument("controller: unknown strategy '" + config.name +
                              "' (known: diff_drive)");
}

void loadStrategyParams(const std::string& file, StrategyConfig& config) {
  const YamlField root = YamlField::loadFile(file);
  if (root.has("diff_drive")) {
    const YamlField d = root["diff_drive"];
    DiffDriveParams& p = config.diff_drive;
    p.pwm_nominal = d.getDouble("pwm_nominal", p.pwm_nominal, 0, 65535);
    p.gain = d.getDouble("gain", p.gain, 0, 1e7);
    p.scale_factor = d.getDouble("scale_factor", p.scale_factor, 0, 1e5);
    p.pwm_min = d.getDouble("pwm_min", p.pwm_min, 0, 65535);
    p.pwm_max = d.getDouble("pwm_max", p.pwm_max, 0, 65535);
  }
}

}  // namespace control
}  // namespace prismbot
