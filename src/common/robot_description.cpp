#include "prismbot/common/robot_description.h"

#include <cmath>
#include <set>

#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace {

constexpr const char* kFormat = "prismbot-robot/1";

void readPair(const YamlField& f, double& a, double& b) {
  const std::vector<double> v = f.asDoubles();
  if (v.size() != 2) f.fail("must be [x, y] (two finite numbers)");
  a = v[0];
  b = v[1];
}

MotorPlacement readMotor(const YamlField& m) {
  MotorPlacement p;
  p.name = m["name"].asString();
  const YamlField output = m["output"];
  const std::string o = output.asString();
  if (o.size() != 2 || o[0] != 'M' || o[1] < '1' || o[1] > '4') {
    output.fail("must be one of M1, M2, M3, M4 (the Crazyflie's motor outputs)");
  }
  p.output = o[1] - '0';
  readPair(m["position"], p.x, p.y);
  readPair(m["axis"], p.axis_x, p.axis_y);
  if (std::hypot(p.axis_x, p.axis_y) < 1e-9) m["axis"].fail("must not be zero");
  const YamlField like = m["like"];
  p.like = like.asString();
  if (p.like != "left" && p.like != "right") {
    like.fail("must be left or right (the thesis motor it is built like)");
  }
  return p;
}

LogBlockDescription readLogBlock(const YamlField& b) {
  LogBlockDescription d;
  d.name = b["name"].asString();
  d.period_ms = static_cast<int>(b["period_ms"].asInt(10, 2540));
  if (d.period_ms % 10 != 0)
    b["period_ms"].fail("must be a multiple of 10 ms (the firmware's unit)");
  const YamlField vars = b["variables"];
  if (!vars.node().IsSequence() || vars.size() == 0) vars.fail("must list group.name variables");
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const std::string v = vars.at(i).asString();
    const auto dot = v.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == v.size()) {
      vars.at(i).fail("must be group.name (the firmware's log variable, e.g. gyro.z)");
    }
    d.variables.push_back(v);
  }
  return d;
}

}  // namespace

std::vector<LogBlockDescription> defaultLogBlocks() {
  return {{"imu", 10, {"gyro.x", "gyro.y", "gyro.z", "acc.x", "acc.y", "acc.z"}},
          {"battery", 100, {"pm.vbat"}}};
}

int RobotDescription::motorOnOutput(int output) const {
  for (int i = 0; i < motorCount(); ++i) {
    if (motors[static_cast<std::size_t>(i)].output == output) return i;
  }
  return -1;
}

RobotDescription loadRobotDescription(const std::string& file) {
  const YamlField root = YamlField::loadFile(file);
  if (!root.has("format") || root["format"].asString() != kFormat) {
    root["format"].fail(std::string("must be ") + kFormat);
  }
  RobotDescription r;
  r.file = file;
  r.name = root["name"].asString();
  if (root.has("firmware")) {
    const std::string fw = root["firmware"].asString();
    if (fw == "stock") {
      r.firmware = RobotFirmware::Stock;
    } else if (fw != "prism") {
      root["firmware"].fail("must be prism or stock");
    }
  }
  if (root.has("pwm_max")) r.pwm_max = static_cast<unsigned>(root["pwm_max"].asInt(1, 65535));
  if (root.has("notes")) root["notes"].asString();
  const YamlField motors = root["motors"];
  if (!motors.node().IsSequence() || motors.size() < static_cast<std::size_t>(kMinMotors) ||
      motors.size() > static_cast<std::size_t>(kMaxMotors)) {
    motors.fail("must list 2 to 4 motors");
  }
  std::set<int> wired;
  for (std::size_t i = 0; i < motors.size(); ++i) {
    const MotorPlacement m = readMotor(motors.at(i));
    if (!wired.insert(m.output).second) {
      motors.at(i)["output"].fail("M" + std::to_string(m.output) + " is wired twice");
    }
    r.motors.push_back(m);
  }
  if (r.firmware == RobotFirmware::Prism &&
      (r.motorCount() != 2 || r.motorOnOutput(4) < 0 || r.motorOnOutput(1) < 0)) {
    root["firmware"].fail(
        "the Prism firmware's packet drives exactly M4 and M1; use stock for other wiring or "
        "more motors");
  }
  if (root.has("logging")) {
    const YamlField logging = root["logging"];
    if (!logging.node().IsSequence()) logging.fail("must list log blocks ([] for none)");
    r.logging.clear();
    std::set<std::string> names;
    for (std::size_t i = 0; i < logging.size(); ++i) {
      r.logging.push_back(readLogBlock(logging.at(i)));
      if (!names.insert(r.logging.back().name).second) {
        logging.at(i)["name"].fail("two log blocks named " + r.logging.back().name);
      }
    }
  }
  root.rejectUnknownKeys();
  return r;
}

}  // namespace prismbot
