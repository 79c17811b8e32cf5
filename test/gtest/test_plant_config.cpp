#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "prismbot/common/yaml_fields.h"
#include "prismbot/sim/plant_config.h"
#include "test_files.h"
#include "thesis_table.h"

using prismbot::YamlError;
using prismbot::sim::loadPlantConfig;

namespace {

std::string readDefault() {
  std::ifstream in(defaultPlantFile());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes a variant of the default plant file and returns the error it raises.
std::string errorOf(const std::string& text) {
  return test_files::yamlErrorOf("plant_variant.yaml", text,
                                 [](const std::string& file) { loadPlantConfig(file); });
}

}  // namespace

TEST(PlantConfig, DefaultFileHasTheObservedEffectsOnAndTheUnobservedOff) {
  const auto c = loadPlantConfig(defaultPlantFile());
  EXPECT_TRUE(c.noise.enabled && c.spin_up.enabled && c.latency.enabled);
  EXPECT_FALSE(c.battery.enabled || c.floor.enabled || c.lurch.enabled);
  // The carry-over the 0/0 rows allow: a few ms (plant_solver's test measures the bound).
  EXPECT_LE(c.latency.command + c.spin_up.tau_down, 0.005);
  EXPECT_DOUBLE_EQ(c.session.yaw_offset, 0.0);
  EXPECT_DOUBLE_EQ(c.mocap.rate, 120.0);
  EXPECT_DOUBLE_EQ(c.mocap.calibration_error, 0.0005);
}

TEST(PlantConfig, ErrorsNameTheFileAndField) {
  const std::string text = readDefault();
  std::string e = errorOf(std::regex_replace(text, std::regex("tau: 0\\.0015 "), "tau: -1 "));
  EXPECT_NE(e.find("plant_variant.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("spin_up.tau"), std::string::npos) << e;

  e = errorOf(
      std::regex_replace(text, std::regex("\\s+- \\{left: 30000, right: 30000[^\\n]*"), ""));
  EXPECT_NE(e.find("no cell for left 30000"), std::string::npos) << e;

  e = errorOf(std::regex_replace(text, std::regex("dt: 0\\.5"), "dt: .nan"));
  EXPECT_NE(e.find("table.dt"), std::string::npos) << e;

  e = errorOf(std::regex_replace(text, std::regex("mean: \\[0\\.02155, -0\\.001207, 0\\.05\\]"),
                                 "mean: [1, 2]"));
  EXPECT_NE(e.find("cells[15].mean"), std::string::npos) << e;

  EXPECT_THROW(loadPlantConfig("/nonexistent/plant.yaml"), YamlError);
}

// The example: `right_gian: 0.75` in a damaged plant gave an undamaged robot.
TEST(PlantConfig, AnUnknownKeyIsNamedWithTheNearestKnownOne) {
  std::ifstream in(std::string(PRISMBOT_CONFIG_DIR) + "/plant_damaged_leg.yaml");
  std::stringstream s;
  s << in.rdbuf();
  ASSERT_NE(s.str().find("right_gain: 0.75"), std::string::npos);
  const std::string e =
      errorOf(std::regex_replace(s.str(), std::regex("right_gain: 0\\.75"), "right_gian: 0.75"));
  EXPECT_NE(e.find("legs.right_gian: unknown key (did you mean 'right_gain'?)"), std::string::npos)
      << e;
  EXPECT_NE(errorOf(s.str() + "lurchh:\n  enabled: false\n").find("lurchh: unknown key"),
            std::string::npos);
}

TEST(PlantConfig, EveryShippedPlantHasOnlyKnownKeys) {
  for (const char* name : {"plant_default", "plant_damaged_leg", "plant_weak_battery"}) {
    EXPECT_NO_THROW(loadPlantConfig(std::string(PRISMBOT_CONFIG_DIR) + "/" + name + ".yaml"))
        << name;
  }
}

TEST(PlantConfig, DisableEffectKnowsItsNames) {
  auto c = loadPlantConfig(defaultPlantFile());
  for (const char* const* e = prismbot::sim::effectNames(); *e; ++e)
    prismbot::sim::disableEffect(c, *e);
  EXPECT_FALSE(c.noise.enabled || c.spin_up.enabled || c.latency.enabled || c.battery.enabled ||
               c.floor.enabled || c.lurch.enabled);
  EXPECT_THROW(prismbot::sim::disableEffect(c, "gravity"), std::invalid_argument);
}

TEST(PlantConfig, DisablingAllIsDisablingEachEffect) {
  auto c = loadPlantConfig(defaultPlantFile());
  prismbot::sim::disableEffect(c, "all");
  EXPECT_FALSE(c.noise.enabled || c.spin_up.enabled || c.latency.enabled || c.battery.enabled ||
               c.floor.enabled || c.lurch.enabled);
}
