// Which Motive rigid body is which robot: a YAML list of rigid-body names (or
// NatNet ids) and the robot namespace each one's pose and TF go to.
#pragma once

#include <string>
#include <vector>

#include "prismbot/mocap/body_pose.h"

namespace prismbot {
namespace mocap {

struct BodyEntry {
  std::string name;   // Motive's rigid-body name; "" when matched by id
  int id = -1;        // NatNet id; -1 when matched by name
  std::string robot;  // namespace: <robot>/pose, TF world -> <robot>/base_link
  // rad: the rigid body's x axis less the robot's forward (scripts/calibrate_body
  // writes it); removed from every pose before it is published.
  double yaw_offset = 0.0;
};

class BodyMap {
 public:
  // Throws YamlError naming the file and entry (duplicate robots, no name or id, ...).
  static BodyMap loadFile(const std::string& file);
  explicit BodyMap(std::vector<BodyEntry> entries);
  // The entry a pose belongs to, or nullptr. Names match before ids.
  const BodyEntry* find(const BodyPose& p) const;
  const std::vector<BodyEntry>& entries() const { return entries_; }

 private:
  std::vector<BodyEntry> entries_;
};

}  // namespace mocap
}  // namespace prismbot
