// Each nodelet's parameter table (the defaults it runs with) against the yaml
// in config/ that documents them: the same names, the same values. A default
// changed in one place and not the other fails here.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <string>

#include "prismbot/collect/collector_params.h"
#include "prismbot/control/controller_params.h"
#include "prismbot/estimation/estimator_params.h"
#include "prismbot/mocap/mocap_params.h"
#include "prismbot/radio/radio_params.h"
#include "prismbot/sim/fleet_sim_params.h"
#include "prismbot/sim/sim_bot_params.h"

using namespace prismbot;

namespace {

// "area: {x_min: 1}" -> {"area/x_min": node}.
void flatten(const YAML::Node& node, const std::string& prefix,
             std::map<std::string, YAML::Node>& out) {
  for (const auto& kv : node) {
    const std::string name = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      flatten(kv.second, name + "/", out);
    } else {
      out[name] = kv.second;
    }
  }
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

// Empty when the yaml value is the table's default, else why not.
std::string mismatch(const ParamValue& fallback, const YAML::Node& v) {
  try {
    if (const bool* b = std::get_if<bool>(&fallback)) {
      if (v.as<bool>() != *b) return "is " + v.as<std::string>();
    } else if (const int* i = std::get_if<int>(&fallback)) {
      if (v.as<long>() != *i) return "is " + v.as<std::string>();
    } else if (const double* d = std::get_if<double>(&fallback)) {
      if (!close(v.as<double>(), *d)) return "is " + v.as<std::string>();
    } else if (const std::string* s = std::get_if<std::string>(&fallback)) {
      if (!v.IsScalar() || v.as<std::string>() != *s) return "is '" + v.as<std::string>() + "'";
    } else {
      const auto& list = std::get<std::vector<double>>(fallback);
      if (!v.IsSequence() || v.size() != list.size()) return "has another length";
      for (std::size_t k = 0; k < list.size(); ++k) {
        if (!close(v[k].as<double>(), list[k])) return "differs at element " + std::to_string(k);
      }
    }
  } catch (const YAML::Exception& e) {
    return std::string("is of another type (") + e.what() + ")";
  }
  return "";
}

void expectYamlMatches(const ParamTable& table, const std::string& file) {
  SCOPED_TRACE(file);
  std::map<std::string, YAML::Node> yaml;
  flatten(YAML::LoadFile(std::string(PRISMBOT_CONFIG_DIR) + "/" + file), "", yaml);
  for (const ParamSpec& s : table.specs()) {
    const auto it = yaml.find(s.name);
    if (it == yaml.end()) {
      ADD_FAILURE() << file << " does not document " << table.owner() << "'s '" << s.name
                    << "' (default " << toString(s.fallback) << ")";
      continue;
    }
    const std::string why = mismatch(s.fallback, it->second);
    EXPECT_EQ(why, "") << file << ": '" << s.name << "' " << why << ", the code's default is "
                       << toString(s.fallback);
  }
  for (const auto& kv : yaml) {
    EXPECT_TRUE(table.known(kv.first)) << file << ": " << table.unknownMessage(kv.first);
  }
}

}  // namespace

TEST(ParamDefaults, RadioYamlIsTheDriversDefaults) {
  expectYamlMatches(radio::radioParamTable(), "radio.yaml");
}

TEST(ParamDefaults, MocapYamlIsTheListenersDefaults) {
  expectYamlMatches(mocap::mocapParamTable(), "mocap.yaml");
}

TEST(ParamDefaults, SimBotYamlIsTheSimulatorsDefaults) {
  expectYamlMatches(sim::simBotParamTable(), "sim_bot.yaml");
}

TEST(ParamDefaults, FleetSimYamlIsTheFleetSimulatorsDefaults) {
  expectYamlMatches(sim::fleetSimParamTable(), "fleet_sim.yaml");
}

TEST(ParamDefaults, CollectorYamlIsTheCollectorsDefaults) {
  expectYamlMatches(collect::collectorParamTable(), "collector.yaml");
}

TEST(ParamDefaults, ControllerYamlIsTheControllersDefaults) {
  expectYamlMatches(control::controllerParamTable(), "controller.yaml");
}

TEST(ParamDefaults, EstimatorYamlIsTheEstimatorsDefaults) {
  expectYamlMatches(estimation::estimatorParamTable(), "estimator.yaml");
}

TEST(ParamDefaults, EveryDefaultIsInItsOwnRange) {
  for (const ParamTable* t :
       {&radio::radioParamTable(), &mocap::mocapParamTable(), &sim::simBotParamTable(),
        &sim::fleetSimParamTable(), &collect::collectorParamTable(),
        &control::controllerParamTable(), &estimation::estimatorParamTable()}) {
    for (const ParamSpec& s : t->specs()) {
      std::vector<double> numbers;
      if (const int* i = std::get_if<int>(&s.fallback)) numbers = {double(*i)};
      if (const double* d = std::get_if<double>(&s.fallback)) numbers = {*d};
      if (const auto* l = std::get_if<std::vector<double>>(&s.fallback)) numbers = *l;
      for (double x : numbers) {
        EXPECT_TRUE(x >= s.min && x <= s.max) << t->owner() << " '" << s.name << "': default " << x
                                              << " outside [" << s.min << ", " << s.max << "]";
      }
    }
  }
}

TEST(ParamDefaults, AnUnknownNameIsNamedWithTheNearestKnownOne) {
  const ParamTable& radio = radio::radioParamTable();
  EXPECT_FALSE(radio.known("comand_timeout"));
  EXPECT_EQ(radio.unknownMessage("comand_timeout"),
            "unknown parameter 'comand_timeout' (did you mean 'command_timeout'?)");
  EXPECT_EQ(radio.unknownMessage("zzzz"), "unknown parameter 'zzzz' (none of prismbot/Radio's)");
  // A strategy's section is read by the strategy, not the controller's table.
  EXPECT_TRUE(control::controllerParamTable().known("diff_drive/gain"));
  EXPECT_FALSE(control::controllerParamTable().known("diff_drivex/gain"));
}
