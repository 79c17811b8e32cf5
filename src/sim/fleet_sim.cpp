#include "prismbot/sim/fleet_sim.h"

#include <cmath>
#include <stdexcept>

#include "prismbot/sim/plant_solver.h"

namespace prismbot {
namespace sim {
namespace {

std::vector<double> radiiOf(const std::vector<FleetRobot>& robots) {
  std::vector<double> r;
  for (const FleetRobot& b : robots) r.push_back(b.footprint_radius);
  return r;
}

}  // namespace

FleetRobot readFleetRobot(const YamlField& r, SolvedPlants& plants) {
  FleetRobot b;
  b.name = r["name"].asString();
  const std::string plant = r["plant_file"].asString();
  if (!plants.count(plant)) plants[plant] = loadSolvedPlant(plant);
  b.plant = plants[plant];
  b.seed = static_cast<std::uint64_t>(r["seed"].asInt(0, 1L << 40));
  const std::vector<double> s = r["start"].asDoubles();
  if (s.size() != 3) r["start"].fail("must be [x, y, yaw]");
  b.start = Pose2D{s[0], s[1], s[2]};
  b.footprint_radius = r["footprint_radius"].asDouble(1e-3, 1.0);
  return b;
}

std::vector<FleetRobot> loadFleetRobots(const std::string& file) {
  const YamlField root = YamlField::loadFile(file);
  if (root["format"].asString() != "prismbot-fleet-sim/1")
    root["format"].fail("must be prismbot-fleet-sim/1");
  SolvedPlants plants;
  std::vector<FleetRobot> out;
  const YamlField robots = root["robots"];
  for (std::size_t i = 0; i < robots.size(); ++i)
    out.push_back(readFleetRobot(robots.at(i), plants));
  root.rejectUnknownKeys();
  return out;
}

FleetSim::FleetSim(const std::vector<FleetRobot>& robots, double contact_period)
    : radii_(radiiOf(robots)), contacts_(radii_), contact_period_(contact_period) {
  if (robots.empty()) throw std::invalid_argument("fleet sim: no robots");
  for (const FleetRobot& r : robots) {
    if (std::abs(r.plant.physics_dt - robots.front().plant.physics_dt) > 1e-12) {
      throw std::invalid_argument(
          "fleet sim: " + r.name + "'s plant steps " + std::to_string(r.plant.physics_dt) + " s, " +
          robots.front().name + "'s " + std::to_string(robots.front().plant.physics_dt) +
          " s: one clock needs one physics step");
    }
    names_.push_back(r.name);
    rigs_.push_back(std::make_unique<SimRig>(r.plant, r.seed, r.start));
  }
  frames_.resize(robots.size());
  positions_.resize(robots.size());
}

void FleetSim::step() {
  for (std::size_t i = 0; i < rigs_.size(); ++i) frames_[i] = rigs_[i]->step();
  new_contacts_.clear();
  const double now = time();
  if (now + 1e-12 >= next_contact_) {
    for (std::size_t i = 0; i < rigs_.size(); ++i) {
      const Pose2D& p = rigs_[i]->plant().pose();
      positions_[i] = Eigen::Vector2d(p.x, p.y);
    }
    new_contacts_ = contacts_.update(now, positions_);
    const std::vector<Eigen::Vector2d> pushed = pushApart(positions_, radii_);
    for (std::size_t i = 0; i < rigs_.size(); ++i) {
      if (!pushed[i].isZero()) rigs_[i]->displace(pushed[i].x(), pushed[i].y());
    }
    next_contact_ += contact_period_;
  }
}

}  // namespace sim
}  // namespace prismbot
