#include "prismbot/sim/plant_config.h"

#include <cmath>
#include <stdexcept>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace sim {
namespace {

MotionTable loadTable(const YamlField& t) {
  const double dt = t["dt"].asDouble(1e-3, 60.0);
  const std::vector<double> levels = t["pwm_levels"].asDoubles();
  const std::size_t n = levels.size();
  if (n < 2) t["pwm_levels"].fail("needs at least two levels");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(levels[i] > levels[i - 1])) t["pwm_levels"].fail("must be strictly ascending");
  }
  // motors: 2 (the thesis robot, cells keyed left: and right:) unless said.
  const int motors =
      t.has("motors") ? static_cast<int>(t["motors"].asInt(kMinMotors, kMaxMotors)) : 2;
  std::size_t count = 1;
  for (int m = 0; m < motors; ++m) count *= n;
  const YamlField cells = t["cells"];
  std::vector<Eigen::Vector3d> mean(count), std(count);
  std::vector<bool> seen(count, false);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const YamlField c = cells.at(k);
    auto index = [&](const YamlField& f) {
      const double v = f.asDouble();
      for (std::size_t i = 0; i < n; ++i) {
        if (levels[i] == v) return i;
      }
      f.fail("is not one of pwm_levels");
    };
    std::size_t idx = 0;
    if (c.has("pwm") || motors != 2) {
      const YamlField pwm = c["pwm"];
      if (pwm.size() != static_cast<std::size_t>(motors)) {
        pwm.fail("needs one PWM per motor (" + std::to_string(motors) + ")");
      }
      for (std::size_t m = 0; m < pwm.size(); ++m) idx = idx * n + index(pwm.at(m));
    } else {
      idx = index(c["left"]) * n + index(c["right"]);
    }
    if (seen[idx]) c.fail("a second cell for the same command");
    seen[idx] = true;
    mean[idx] = c["mean"].asVector3();
    std[idx] = c["std"].asVector3();
    if ((std[idx].array() < 0).any()) c["std"].fail("spreads must not be negative");
  }
  const MotionTable table(levels, mean, std, dt, motors);
  for (std::size_t idx = 0; idx < count; ++idx) {
    if (!seen[idx]) {
      cells.fail(motors == 2 ? "no cell for left " + std::to_string(levels[idx / n]) + ", right " +
                                   std::to_string(levels[idx % n])
                             : "no cell for PWM " + table.cellPwm(idx).toString());
    }
  }
  return table;
}

}  // namespace

PlantConfig loadPlantConfig(const std::string& file) {
  const YamlField root = YamlField::loadFile(file);
  PlantConfig c;
  if (root.has("name")) c.name = root["name"].asString();
  c.table = loadTable(root["table"]);
  c.physics_dt = root.getDouble("physics_dt", c.physics_dt, 1e-5, 0.01);

  if (root.has("noise")) {
    const YamlField f = root["noise"];
    c.noise.enabled = f.getBool("enabled", c.noise.enabled);
    c.noise.tau = f.getDouble("tau", c.noise.tau, 1e-3, 10.0);
    c.noise.scale = f.getDouble("scale", c.noise.scale, 0.0, 10.0);
  }
  if (root.has("spin_up")) {
    const YamlField f = root["spin_up"];
    c.spin_up.enabled = f.getBool("enabled", c.spin_up.enabled);
    c.spin_up.tau = f.getDouble("tau", c.spin_up.tau, 1e-4, 1.0);
    c.spin_up.tau_down = f.getDouble("tau_down", c.spin_up.tau, 1e-4, 1.0);
  }
  if (root.has("latency")) {
    const YamlField f = root["latency"];
    c.latency.enabled = f.getBool("enabled", c.latency.enabled);
    c.latency.command = f.getDouble("command", c.latency.command, 0.0, 1.0);
    c.latency.mocap = f.getDouble("mocap", c.latency.mocap, 0.0, 1.0);
  }
  if (root.has("legs")) {
    const YamlField f = root["legs"];
    c.legs.left_gain = f.getDouble("left_gain", c.legs.left_gain, 0.0, 2.0);
    c.legs.right_gain = f.getDouble("right_gain", c.legs.right_gain, 0.0, 2.0);
    if (f.has("gains")) {
      c.legs.gains = f["gains"].asDoubles();
      if (c.legs.gains.size() != static_cast<std::size_t>(c.table.motors()) ||
          c.table.motors() == 2) {
        f["gains"].fail(
            "needs one gain per motor of a table of more than two (two: left_gain, "
            "right_gain)");
      }
      for (double g : c.legs.gains) {
        if (!(g >= 0.0 && g <= 2.0)) f["gains"].fail("each must be in [0, 2]");
      }
    }
  }
  if (root.has("battery")) {
    const YamlField f = root["battery"];
    c.battery.enabled = f.getBool("enabled", c.battery.enabled);
    c.battery.capacity = f.getDouble("capacity", c.battery.capacity, 1.0, 1e6);
    c.battery.initial_used = f.getDouble("initial_used", c.battery.initial_used, 0.0, 1.0);
    c.battery.end_pwm_factor = f.getDouble("end_pwm_factor", c.battery.end_pwm_factor, 0.0, 1.0);
    c.battery.full_duty_pwm = f.getDouble("full_duty_pwm", c.battery.full_duty_pwm, 1.0, 65535);
    c.battery.voltage_full = f.getDouble("voltage_full", c.battery.voltage_full, 0.5, 50.0);
    c.battery.voltage_empty =
        f.getDouble("voltage_empty", c.battery.voltage_empty, 0.0, c.battery.voltage_full);
    c.battery.voltage_sag = f.getDouble("voltage_sag", c.battery.voltage_sag, 0.0, 5.0);
  }
  if (root.has("imu")) {
    const YamlField f = root["imu"];
    c.imu.enabled = f.getBool("enabled", c.imu.enabled);
    c.imu.rate = f.getDouble("rate", c.imu.rate, 1.0, 1000.0);
    c.imu.gyro_noise = f.getDouble("gyro_noise", c.imu.gyro_noise, 0.0, 100.0);
    c.imu.gyro_bias = f.getDouble("gyro_bias", c.imu.gyro_bias, -100.0, 100.0);
    c.imu.gyro_vibration = f.getDouble("gyro_vibration", c.imu.gyro_vibration, 0.0, 2000.0);
    c.imu.gyro_range = f.getDouble("gyro_range", c.imu.gyro_range, 1.0, 10000.0);
    c.imu.acc_noise = f.getDouble("acc_noise", c.imu.acc_noise, 0.0, 10.0);
    c.imu.acc_vibration = f.getDouble("acc_vibration", c.imu.acc_vibration, 0.0, 100.0);
    c.imu.acc_range = f.getDouble("acc_range", c.imu.acc_range, 1.0, 100.0);
  }
  if (root.has("floor")) {
    const YamlField f = root["floor"];
    c.floor.enabled = f.getBool("enabled", c.floor.enabled);
    c.floor.amplitude = f.getDouble("amplitude", c.floor.amplitude, 0.0, 0.8);
    c.floor.wavelength = f.getDouble("wavelength", c.floor.wavelength, 1e-3, 100.0);
    c.floor.turn_bias = f.getDouble("turn_bias", c.floor.turn_bias, 0.0, 100.0);
    if (f.has("waves")) c.floor.waves = static_cast<int>(f["waves"].asInt(1, 64));
    if (f.has("seed")) c.floor.seed = static_cast<unsigned>(f["seed"].asInt(0, 1L << 31));
  }
  if (root.has("lurch")) {
    const YamlField f = root["lurch"];
    c.lurch.enabled = f.getBool("enabled", c.lurch.enabled);
    c.lurch.period = f.getDouble("period", c.lurch.period, 1e-3, 10.0);
    c.lurch.depth = f.getDouble("depth", c.lurch.depth, 0.0, 1.0);
    c.lurch.sharpness = f.getDouble("sharpness", c.lurch.sharpness, 0.0, 64.0);
  }
  if (root.has("mocap")) {
    const YamlField f = root["mocap"];
    c.mocap.rate = f.getDouble("rate", c.mocap.rate, 1.0, 2000.0);
    c.mocap.position_noise = f.getDouble("position_noise", c.mocap.position_noise, 0.0, 0.1);
    c.mocap.yaw_noise = f.getDouble("yaw_noise", c.mocap.yaw_noise, 0.0, 1.0);
    c.mocap.calibration_error =
        f.getDouble("calibration_error", c.mocap.calibration_error, 0.0, 0.1);
    c.mocap.calibration_wavelength =
        f.getDouble("calibration_wavelength", c.mocap.calibration_wavelength, 1e-3, 100.0);
    c.mocap.drop_probability = f.getDouble("drop_probability", c.mocap.drop_probability, 0.0, 0.99);
  }
  if (root.has("session")) {
    const YamlField f = root["session"];
    c.session.yaw_offset = f.getDouble("yaw_offset", c.session.yaw_offset, -M_PI, M_PI);
    c.session.grip = f.getDouble("grip", c.session.grip, 0.1, 3.0);
    c.session.turn_bias = f.getDouble("turn_bias", c.session.turn_bias, -10.0, 10.0);
  }
  if (root.has("firmware")) {
    const YamlField f = root["firmware"];
    c.firmware.min_pwm = f.getDouble("min_pwm", c.firmware.min_pwm, 0.0, 65535);
    c.firmware.max_pwm = f.getDouble("max_pwm", c.firmware.max_pwm, 0.0, 65535);
    c.firmware.watchdog_stop = f.getDouble("watchdog_stop", c.firmware.watchdog_stop, 0.01, 60.0);
  }
  // scripts/fit_plant's estimates and their standard errors: documentation only.
  (void)root.has("identified");
  root.rejectUnknownKeys();  // a misspelt effect must not leave the robot undamaged
  return c;
}

const char* const* effectNames() {
  static const char* const names[] = {"noise", "spin_up", "latency", "battery",
                                      "floor", "lurch",   nullptr};
  return names;
}

void disableEffect(PlantConfig& c, const std::string& effect) {
  c.solve = SolveSummary();
  if (effect == "all") {
    for (const char* const* e = effectNames(); *e; ++e) disableEffect(c, *e);
  } else if (effect == "noise") {
    c.noise.enabled = false;
  } else if (effect == "spin_up") {
    c.spin_up.enabled = false;
  } else if (effect == "latency") {
    c.latency.enabled = false;
  } else if (effect == "battery") {
    c.battery.enabled = false;
  } else if (effect == "floor") {
    c.floor.enabled = false;
  } else if (effect == "lurch") {
    c.lurch.enabled = false;
  } else {
    throw std::invalid_argument(
        "unknown plant effect '" + effect +
        "' (known: noise, spin_up, latency, battery, floor, lurch, or all)");
  }
}

}  // namespace sim
}  // namespace prismbot
