#include "prismbot/control/strategy_factory.h"

#include <stdexcept>

#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace control {

std::unique_ptr<Strategy> makeStrategy(const StrategyConfig& config) {
  if (config.name == "diff_drive") return std::make_unique<DiffDriveStrategy>(config.diff_drive);
  if (config.name == "mdp") {
    if (config.mdp.model_file.empty()) throw std::invalid_argument("mdp/model_file: is required");
    std::shared_ptr<const MotionModel> model =
        loadMotionModel(config.mdp.model_file, config.mdp.step);
    return std::make_unique<MdpStrategy>(config.mdp, model);
  }
  throw std::invalid_argument("controller: unknown strategy '" + config.name +
                              "' (known: diff_drive, mdp)");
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
  if (root.has("mdp")) {
    const YamlField m = root["mdp"];
    MdpParams& p = config.mdp;
    if (m.has("model_file")) p.model_file = m["model_file"].asString();
    p.w1 = m.getDouble("w1", p.w1, 0, 1e9);
    p.w2 = m.getDouble("w2", p.w2, 0, 1e9);
    p.bias_tau = m.getDouble("bias_tau", p.bias_tau, 0, 1e4);
    p.bias_limit = m.getDouble("bias_limit", p.bias_limit, 0, 0.1);
    p.w_progress = m.getDouble("w_progress", p.w_progress, 0, 1e9);
    p.w_terminal = m.getDouble("w_terminal", p.w_terminal, 0, 1e9);
    p.discount = m.getDouble("discount", p.discount, 0, 1);
    if (m.has("horizon")) p.horizon = static_cast<int>(m["horizon"].asInt(1, 100));
    if (m.has("nx")) p.grid.nx = static_cast<int>(m["nx"].asInt(3, 1001));
    if (m.has("ny")) p.grid.ny = static_cast<int>(m["ny"].asInt(3, 1001));
    if (m.has("nh")) p.grid.nh = static_cast<int>(m["nh"].asInt(4, 720));
    p.grid.cell = m.getDouble("cell", p.grid.cell, 1e-4, 1.0);
    p.lookahead = m.getDouble("lookahead", p.lookahead, 0, 1);
    p.step = m.getDouble("step", p.step, 1e-3, 10);
    if (m.has("solver")) p.solver = m["solver"].asString();
    if (m.has("levels")) p.levels = m["levels"].asDoubles();
  }
}

}  // namespace control
}  // namespace prismbot
