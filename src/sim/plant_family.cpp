#include "prismbot/sim/plant_family.h"

#include <cstdio>
#include <random>
#include <stdexcept>
#include <utility>

#include "prismbot/common/param_table.h"
#include "prismbot/common/yaml_fields.h"
#include "prismbot/sim/plant_solver.h"
#include "prismbot/sim/seed_mix.h"
#include "prismbot/sim/solved_plant_cache.h"

namespace prismbot {
namespace sim {
namespace {

struct Field {
  const char* name;
  double* (*get)(PlantConfig&);
  bool* (*effect)(PlantConfig&);  // the effect the field belongs to, or null
};

#define PRISMBOT_FIELD(path, effect)                       \
  Field {                                                  \
#path, [](PlantConfig & c) { return &c.path; }, effect \
  }

bool* noEffect(PlantConfig&) { return nullptr; }

const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      PRISMBOT_FIELD(noise.tau, [](PlantConfig& c) { return &c.noise.enabled; }),
      PRISMBOT_FIELD(noise.scale, [](PlantConfig& c) { return &c.noise.enabled; }),
      PRISMBOT_FIELD(spin_up.tau, [](PlantConfig& c) { return &c.spin_up.enabled; }),
      PRISMBOT_FIELD(spin_up.tau_down, [](PlantConfig& c) { return &c.spin_up.enabled; }),
      PRISMBOT_FIELD(latency.command, [](PlantConfig& c) { return &c.latency.enabled; }),
      PRISMBOT_FIELD(latency.mocap, [](PlantConfig& c) { return &c.latency.enabled; }),
      PRISMBOT_FIELD(battery.capacity, [](PlantConfig& c) { return &c.battery.enabled; }),
      PRISMBOT_FIELD(battery.initial_used, [](PlantConfig& c) { return &c.battery.enabled; }),
      PRISMBOT_FIELD(battery.end_pwm_factor, [](PlantConfig& c) { return &c.battery.enabled; }),
      PRISMBOT_FIELD(floor.amplitude, [](PlantConfig& c) { return &c.floor.enabled; }),
      PRISMBOT_FIELD(floor.turn_bias, [](PlantConfig& c) { return &c.floor.enabled; }),
      PRISMBOT_FIELD(floor.wavelength, [](PlantConfig& c) { return &c.floor.enabled; }),
      PRISMBOT_FIELD(lurch.period, [](PlantConfig& c) { return &c.lurch.enabled; }),
      PRISMBOT_FIELD(lurch.depth, [](PlantConfig& c) { return &c.lurch.enabled; }),
      PRISMBOT_FIELD(legs.left_gain, noEffect),
      PRISMBOT_FIELD(legs.right_gain, noEffect),
      PRISMBOT_FIELD(session.yaw_offset, noEffect),
      PRISMBOT_FIELD(session.grip, noEffect),
      PRISMBOT_FIELD(session.turn_bias, noEffect),
      PRISMBOT_FIELD(mocap.position_noise, noEffect),
      PRISMBOT_FIELD(mocap.yaw_noise, noEffect),
      PRISMBOT_FIELD(mocap.calibration_error, noEffect),
      PRISMBOT_FIELD(mocap.drop_probability, noEffect),
      PRISMBOT_FIELD(imu.gyro_bias, [](PlantConfig& c) { return &c.imu.enabled; }),
      PRISMBOT_FIELD(imu.gyro_vibration, [](PlantConfig& c) { return &c.imu.enabled; }),
      PRISMBOT_FIELD(imu.acc_vibration, [](PlantConfig& c) { return &c.imu.enabled; }),
      PRISMBOT_FIELD(battery.voltage_sag, noEffect),
  };
  return f;
}

#undef PRISMBOT_FIELD

std::string directoryOf(const std::string& file) {
  const auto slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
}

}  // namespace

std::vector<std::string> plantParameterNames() {
  std::vector<std::string> names;
  for (const Field& f : fields()) names.emplace_back(f.name);
  return names;
}

void setPlantParameter(PlantConfig& plant, const std::string& name, double value) {
  for (const Field& f : fields()) {
    if (name != f.name) continue;
    *f.get(plant) = value;
    if (bool* on = f.effect(plant)) *on = true;
    plant.solve = SolveSummary();
    return;
  }
  std::string known;
  for (const std::string& n : plantParameterNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown plant parameter '" + name + "' (did you mean '" +
                              nearestName(name, plantParameterNames()) + "'? known: " + known +
                              ")");
}

PlantFamily loadPlantFamily(const std::string& file) {
  const YamlField root = YamlField::loadFile(file);
  PlantFamily f;
  f.file = file;
  const std::string base = root["base"].asString();
  f.base_file = !base.empty() && base[0] == '/' ? base : directoryOf(file) + "/" + base;
  f.base = loadPlantConfig(f.base_file);
  f.members = static_cast<int>(root.has("members") ? root["members"].asInt(1, 1000) : 8);
  f.seed = static_cast<std::uint64_t>(root.has("seed") ? root["seed"].asInt(0, 1L << 31) : 1);
  const YamlField ranges = root["ranges"];
  for (auto it = ranges.node().begin(); it != ranges.node().end(); ++it) {
    const std::string name = it->first.as<std::string>();
    const YamlField r = ranges[name];
    const std::vector<double> v = r.asDoubles();
    if (v.size() != 2 || !(v[0] <= v[1])) r.fail("must be [low, high] with low <= high");
    PlantConfig probe = f.base;
    try {
      setPlantParameter(probe, name, v[0]);
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
    f.ranges.push_back({name, v[0], v[1]});
  }
  root.rejectUnknownKeys();
  return f;
}

FamilyMember drawMember(const PlantFamily& family, int k) {
  FamilyMember m;
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::mt19937_64 rng(splitmix(family.seed * 1000003ull + static_cast<std::uint64_t>(k) * 101ull +
                                 static_cast<std::uint64_t>(attempt)));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    m.plant = family.base;
    m.values.clear();
    for (const ParameterRange& r : family.ranges) {
      const double v = r.low + (r.high - r.low) * unit(rng);
      setPlantParameter(m.plant, r.name, v);
      m.values.push_back(v);
    }
    m.plant.name = family.base.name + " member " + std::to_string(k);
    // Kept like a plant file's solve, keyed by the base file and the values drawn.
    std::vector<std::string> drawn;
    for (std::size_t i = 0; i < family.ranges.size(); ++i) {
      char v[40];
      std::snprintf(v, sizeof v, "%.17g", m.values[i]);
      drawn.push_back("member draw " + family.ranges[i].name + " = " + v);
    }
    const std::string cache = solvedPlantCacheFile(family.base_file, drawn);
    if (!readSolvedPlant(cache, m.plant)) {
      solvePlant(m.plant);
      writeSolvedPlant(cache, m.plant);
    }
    if (m.plant.solve.holds()) return m;
    ++m.rejected;
  }
  throw std::runtime_error(family.file + ": member " + std::to_string(k) +
                           ": 50 draws in a row do not reproduce the observed table; "
                           "narrow the ranges");
}

}  // namespace sim
}  // namespace prismbot
