// The plant is its observations: solved, the simulated robot measured the
// thesis' way gives Table 5.1 back (read from data/thesis, not from the plant
// file), and a plant whose carry-over the 0/0 rows rule out cannot be solved.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "prismbot/sim/plant_family.h"
#include "prismbot/sim/plant_solver.h"
#include "prismbot/sim/solved_plant_cache.h"
#include "thesis_table.h"

using namespace prismbot;
using namespace prismbot::sim;

namespace {

// The criterion against the CSV, written out here: each mean within
// max(4 sigma/sqrt(n), 0.1 mm / 0.003 rad), each spread within 4 sigma/sqrt(2(n-1)).
int figuresOff(const std::vector<MeasuredCell>& measured, int n, std::string* first) {
  int off = 0;
  const double floor[3] = {1e-4, 1e-4, 3e-3};
  for (const ThesisCell& t : loadThesisTable()) {
    for (const MeasuredCell& m : measured) {
      if (m.left != t.left || m.right != t.right) continue;
      for (int a = 0; a < 3; ++a) {
        const bool mean_off =
            std::abs(m.mean[a] - t.mean[a]) > std::max(4 * t.std[a] / std::sqrt(n), floor[a]);
        const bool spread_off =
            std::abs(m.std[a] - t.std[a]) > 4 * t.std[a] / std::sqrt(2.0 * (n - 1));
        if ((mean_off || spread_off) && off++ == 0 && first) {
          *first = std::to_string(t.left) + "/" + std::to_string(t.right) + " axis " +
                   std::to_string(a) + (mean_off ? " mean " : " spread ") +
                   std::to_string(mean_off ? m.mean[a] : m.std[a]) + " vs " +
                   std::to_string(mean_off ? t.mean[a] : t.std[a]);
        }
      }
    }
  }
  return off;
}

}  // namespace

TEST(PlantSolver, TheDefaultPlantMeasuredTheThesisWayIsTable51) {
  const PlantConfig c = loadSolvedPlant(defaultPlantFile());
  for (int repeats : {20, 100}) {
    // Draws the solve never saw.
    const auto measured = measureThesisWay(c, repeats, 777 + repeats);
    std::string first;
    EXPECT_EQ(figuresOff(measured, repeats, &first), 0) << repeats << " repeats: " << first;
  }
}

TEST(PlantSolver, EveryEffectIsSolvedAwayFromTheMeasuredTable) {
  // A family member with the effects no observation shows switched on: its
  // hidden table differs from the observation, its measurement does not.
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  // (At sizes Table 5.1's spreads allow: a lurch of depth 0.7 makes a step's
  // length depend on where in the lurch it starts, far beyond those spreads.)
  c.lurch.enabled = true;
  c.lurch.depth = 0.2;
  c.floor.enabled = true;
  c.floor.amplitude = 0.05;
  c.floor.turn_bias = 0.3;
  c.latency.command = 0.001;
  solvePlant(c);
  EXPECT_GT((c.steady.mean(30000, 30000) - c.table.mean(30000, 30000)).norm(), 1e-5);
  std::string first;
  EXPECT_EQ(figuresOff(measureThesisWay(c, 100, 4242), 100, &first), 0) << first;
}

TEST(PlantSolver, ACarryOverThe00RowsRuleOutCannotBeSolved) {
  // 25 ms of latency and 80 ms of spin-down (the first plant's guesses): the
  // 0/0 step after a moving one moves, which Table 5.1 says it does not.
  PlantConfig c = loadPlantConfig(defaultPlantFile());
  c.latency.command = 0.025;
  c.spin_up.tau = 0.05;
  c.spin_up.tau_down = 0.08;
  solvePlant(c);
  EXPECT_GT(std::max(c.solve.worst_mean, c.solve.worst_spread), 1.0);
  const auto measured = measureThesisWay(c, 100, 99);
  EXPECT_GT(figuresOff(measured, 100, nullptr), 0);
  EXPECT_GT(std::abs(measured[0].mean.x()), 1e-4);  // 0/0 moves by carry-over
}

TEST(PlantSolver, ARedefinedRigidBodyRotatesWhatTheNextSessionMeasures) {
  PlantConfig c = loadSolvedPlant(defaultPlantFile());
  const double offset = 0.2;  // rad
  c.session.yaw_offset = offset;
  // Measured in a frame turned by +offset, the forward step of 30000/30000
  // shows a sideways part -dx sin(offset) (the solve ignores the session).
  const auto measured = measureThesisWay(c, 60, 5);
  const Eigen::Vector3d t = c.table.mean(30000, 30000);
  const Eigen::Vector3d m = measured.back().mean;
  const double expect_dy = -std::sin(offset) * t.x() + std::cos(offset) * t.y();
  EXPECT_NEAR(m.y(), expect_dy, 4e-4);
  EXPECT_NEAR(m.z(), t.z(), 0.01);  // turning is the same
}

TEST(PlantFamily, EveryMemberReproducesTheTableAndBadRangesAreNamed) {
  const PlantFamily family =
      loadPlantFamily(std::string(PRISMBOT_CONFIG_DIR) + "/plant_family.yaml");
  ASSERT_GE(family.ranges.size(), 5u);
  for (int k = 0; k < 2; ++k) {
    const FamilyMember m = drawMember(family, k);
    EXPECT_LE(m.plant.solve.worst_mean, 1.0);
    EXPECT_LE(m.plant.solve.worst_spread, 1.0);
    for (std::size_t r = 0; r < family.ranges.size(); ++r) {
      EXPECT_GE(m.values[r], family.ranges[r].low);
      EXPECT_LE(m.values[r], family.ranges[r].high);
    }
  }
  const std::string file = testing::TempDir() + "/bad_family.yaml";
  {
    std::ofstream out(file);
    out << "base: " << PRISMBOT_CONFIG_DIR << "/plant_default.yaml\n"
        << "ranges:\n  latency.comand: [0, 0.002]\n";
  }
  try {
    loadPlantFamily(file);
    FAIL() << "a misspelt parameter was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'latency.command'"), std::string::npos)
        << e.what();
  }
}

TEST(PlantSolver, AThreeMotorPlantMeasuredTheThesisWayIsItsPredictedTable) {
  // The table plant_from_placement (Python) predicted for config/robots/prism_three.yaml,
  // read here straight from the file: the independent expectation.
  const std::string file = std::string(PRISMBOT_CONFIG_DIR) + "/plant_three.yaml";
  const YAML::Node cells = YAML::LoadFile(file)["table"]["cells"];
  const PlantConfig c = loadSolvedPlant(file);
  ASSERT_EQ(c.table.motors(), 3);
  ASSERT_EQ(cells.size(), 64u);
  // The criterion, as for Table 5.1, over 64 cells x 3 axes x (mean,
  // spread) = 384 figures: four times Table 5.1's, and steps whose spread is
  // not Gaussian (the disturbance runs on across steps, commands differ before
  // each), so a few figures of a draw pass the 4-sigma line by chance. Held:
  // at most 2 beyond it, none beyond 1.5 times it (seeds 1-5 and 991 show at
  // most 1, at most 1.09 times).
  const int n = 100;
  const std::vector<MeasuredCell> measured = measureThesisWay(c, n, 991);
  const double floor[3] = {1e-4, 1e-4, 3e-3};
  int off = 0, compared = 0;
  double worst = 0.0;
  std::string at;
  for (const YAML::Node& cell : cells) {
    const std::vector<double> pwm = cell["pwm"].as<std::vector<double>>();
    const std::vector<double> mean = cell["mean"].as<std::vector<double>>();
    const std::vector<double> sd = cell["std"].as<std::vector<double>>();
    for (const MeasuredCell& m : measured) {
      if (m.pwm != pwm) continue;
      ++compared;
      for (int a = 0; a < 3; ++a) {
        const double mean_ratio =
            std::abs(m.mean[a] - mean[a]) / std::max(4 * sd[a] / std::sqrt(n), floor[a]);
        const double spread_ratio =
            std::abs(m.std[a] - sd[a]) / (4 * sd[a] / std::sqrt(2.0 * (n - 1)));
        const double ratio = std::max(mean_ratio, spread_ratio);
        off += ratio > 1.0;
        if (ratio > worst) {
          worst = ratio;
          at = std::to_string(pwm[0]) + "/" + std::to_string(pwm[1]) + "/" +
               std::to_string(pwm[2]) + " axis " + std::to_string(a);
        }
      }
    }
  }
  EXPECT_EQ(compared, 64);
  EXPECT_LE(off, 2) << "worst " << worst << " at " << at;
  EXPECT_LE(worst, 1.5) << at;
}

TEST(SolvedPlantCache, AKeptSolveIsTheSolveToTheLastBit) {
  const char* was = std::getenv("PRISMBOT_PLANT_CACHE");
  const std::string before = was ? was : "";
  const std::string dir = ::testing::TempDir() + "solved_plants_test";
  ::setenv("PRISMBOT_PLANT_CACHE", dir.c_str(), 1);
  const std::string file = defaultPlantFile();
  const std::string kept = solvedPlantCacheFile(file, {"floor"});
  ASSERT_FALSE(kept.empty());
  std::remove(kept.c_str());
  const PlantConfig fresh = loadSolvedPlant(file, {"floor"});  // solves, keeps
  PlantConfig again = loadPlantConfig(file);
  disableEffect(again, "floor");
  ASSERT_TRUE(readSolvedPlant(kept, again));
  for (std::size_t k = 0; k < fresh.steady.cells(); ++k) {
    EXPECT_EQ(fresh.steady.cellMean(k), again.steady.cellMean(k)) << k;
    EXPECT_EQ(fresh.steady.cellStd(k), again.steady.cellStd(k)) << k;
  }
  EXPECT_EQ(fresh.solve.worst_spread, again.solve.worst_spread);
  // Another set of effects is another solve; a table of another shape is not read.
  EXPECT_NE(solvedPlantCacheFile(file, {}), kept);
  PlantConfig three = loadPlantConfig(std::string(PRISMBOT_CONFIG_DIR) + "/plant_three.yaml");
  EXPECT_FALSE(readSolvedPlant(kept, three));
  ::setenv("PRISMBOT_PLANT_CACHE", "off", 1);
  EXPECT_EQ(solvedPlantCacheFile(file, {}), "");
  if (was) {
    ::setenv("PRISMBOT_PLANT_CACHE", before.c_str(), 1);
  } else {
    ::unsetenv("PRISMBOT_PLANT_CACHE");
  }
}
