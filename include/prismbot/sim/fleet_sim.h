// Many simulated Prism bots on one clock: each its own plant (and so its own
// motors), seed and start, all stepped together by one physics step, and the
// contacts between their footprint discs (sim/contacts.h) checked as they go:
// discs that overlap push each other apart (every contact_period).
// The fleet's sim nodelet and the fleet experiment (eval/fleet_run) both
// drive it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "prismbot/common/yaml_fields.h"
#include "prismbot/sim/contacts.h"
#include "prismbot/sim/sim_rig.h"

namespace prismbot {
namespace sim {

struct FleetRobot {
  std::string name;
  PlantConfig plant;
  std::uint64_t seed = 1;
  Pose2D start;
  double footprint_radius = 0.03;  // m
};

// Plant files already solved, by file name: each plant is solved once per file read.
using SolvedPlants = std::map<std::string, PlantConfig>;

// One robot entry of a fleet-sim or fleet-run file: its name, plant_file
// (solved), seed, start [x, y, yaw] and footprint_radius. Throws YamlError
// naming file and field.
FleetRobot readFleetRobot(const YamlField& entry, SolvedPlants& plants);

// The robots of a fleet-sim file (format prismbot-fleet-sim/1, written by
// scripts/fleet_launch). Throws YamlError naming file and field.
std::vector<FleetRobot> loadFleetRobots(const std::string& file);

class FleetSim {
 public:
  // Throws std::invalid_argument for no robots, or plants of different physics steps.
  explicit FleetSim(const std::vector<FleetRobot>& robots, double contact_period = 0.01);

  // One physics step of every robot. frames(i): the mocap frames robot i's
  // host gets during it; the contacts that began, when the step checked them.
  void step();
  const std::vector<MocapSample>& frames(std::size_t i) const { return frames_[i]; }
  const std::vector<Contact>& newContacts() const { return new_contacts_; }

  void sendCommand(std::size_t i, double t, const MotorPwm& pwm) { rigs_[i]->sendCommand(t, pwm); }
  double time() const { return rigs_.front()->time(); }
  double physicsDt() const { return rigs_.front()->physicsDt(); }
  std::size_t size() const { return rigs_.size(); }
  const std::string& name(std::size_t i) const { return names_[i]; }
  const SimRig& rig(std::size_t i) const { return *rigs_[i]; }
  const ContactMonitor& contacts() const { return contacts_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<SimRig>> rigs_;
  std::vector<std::vector<MocapSample>> frames_;
  std::vector<double> radii_;  // m, the footprints
  ContactMonitor contacts_;
  std::vector<Contact> new_contacts_;
  std::vector<Eigen::Vector2d> positions_;
  double contact_period_, next_contact_ = 0.0;
};

}  // namespace sim
}  // namespace prismbot
