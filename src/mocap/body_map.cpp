#include "prismbot/mocap/body_map.h"

#include <cmath>
#include <set>

#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace mocap {

BodyMap::BodyMap(std::vector<BodyEntry> entries) : entries_(std::move(entries)) {
  std::set<std::string> robots;
  for (const BodyEntry& e : entries_) {
    if (e.robot.empty()) throw YamlError("a rigid body has no robot namespace");
    if (!robots.insert(e.robot).second) {
      throw YamlError("robot '" + e.robot + "' is given two rigid bodies");
    }
  }
}

BodyMap BodyMap::loadFile(const std::string& file) {
  const YamlField root = YamlField::loadFile(file);
  const YamlField bodies = root["bodies"];
  if (bodies.size() == 0) bodies.fail("lists no rigid bodies");
  std::vector<BodyEntry> entries;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const YamlField b = bodies.at(i);
    BodyEntry e;
    if (b.has("name")) e.name = b["name"].asString();
    if (b.has("id")) e.id = static_cast<int>(b["id"].asInt(0, 1 << 30));
    if (e.name.empty() && e.id < 0) b.fail("needs the rigid body's name (or its NatNet id)");
    e.robot = b["robot"].asString();
    e.yaw_offset = b.getDouble("yaw_offset", 0.0, -M_PI, M_PI);
    if (e.robot.empty() || e.robot.find_first_of(" \t") != std::string::npos) {
      b["robot"].fail("must be a ROS namespace");
    }
    entries.push_back(e);
  }
  root.rejectUnknownKeys();
  try {
    return BodyMap(entries);
  } catch (const YamlError& e) {
    throw YamlError(file + ": " + e.what());
  }
}

const BodyEntry* BodyMap::find(const BodyPose& p) const {
  for (const BodyEntry& e : entries_) {
    if (!e.name.empty() && e.name == p.name) return &e;
  }
  for (const BodyEntry& e : entries_) {
    if (e.name.empty() && e.id >= 0 && e.id == p.id) return &e;
  }
  return nullptr;
}

}  // namespace mocap
}  // namespace prismbot
