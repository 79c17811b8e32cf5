// The C++ reader of robot files holds to the rules of the Python one
// (test/pytest/test_plant_from_placement.py runs the same bad files there).
#include <gtest/gtest.h>

#include "prismbot/common/robot_description.h"
#include "test_files.h"

namespace prismbot {
namespace {

std::string robots() { return std::string(PRISMBOT_CONFIG_DIR) + "/robots/"; }

const char* const kThesis =
    "format: prismbot-robot/1\nname: t\nfirmware: prism\npwm_max: 30000\nmotors:\n"
    "  - {name: left, output: M4, position: [0.0, 0.015], axis: [0.0, 1.0], like: left}\n"
    "  - {name: right, output: M1, position: [0.0, -0.015], axis: [0.0, -1.0], like: right}\n";

using test_files::replaced;

std::string errorOf(const std::string& text) {
  return test_files::yamlErrorOf("robot.yaml", text,
                                 [](const std::string& path) { loadRobotDescription(path); });
}

TEST(RobotDescription, TheThesisRobotIsLeftOnM4RightOnM1PrismFirmware) {
  const RobotDescription r = loadRobotDescription(robots() + "prism_thesis.yaml");
  EXPECT_EQ(r.name, "prism_thesis");
  EXPECT_EQ(r.firmware, RobotFirmware::Prism);
  EXPECT_EQ(r.pwm_max, 30000u);
  ASSERT_EQ(r.motorCount(), 2);
  EXPECT_EQ(r.motors[0].name, "left");
  EXPECT_EQ(r.motors[0].output, 4);
  EXPECT_EQ(r.motors[1].output, 1);
  EXPECT_EQ(r.motorOnOutput(4), 0);
  EXPECT_EQ(r.motorOnOutput(2), -1);
  EXPECT_DOUBLE_EQ(r.motors[1].y, -0.015);
  for (const char* f : {"prism_mirrored.yaml", "prism_staggered.yaml"}) {
    EXPECT_EQ(loadRobotDescription(robots() + f).motorCount(), 2) << f;
  }
}

TEST(RobotDescription, ABadFileNamesTheField) {
  EXPECT_EQ(errorOf(kThesis), "");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replaced(kThesis, "prismbot-robot/1", "prismbot-robot/2"), "format: must be"},
      {std::string(kThesis) + "colour: red\n", "colour: unknown key"},
      {replaced(kThesis, "firmware: prism", "firmware: betaflight"), "firmware: must be"},
      {replaced(kThesis, "output: M1", "output: M5"), "motors[1].output: must be one of M1"},
      {replaced(kThesis, "output: M1", "output: M4"), "motors[1].output: M4 is wired twice"},
      {replaced(kThesis, "position: [0.0, -0.015]", "position: [0.0]"), "motors[1].position"},
      {replaced(kThesis, "axis: [0.0, -1.0]", "axis: [0.0, 0.0]"), "motors[1].axis"},
      {replaced(kThesis, "like: right", "like: middle"), "motors[1].like"},
      {replaced(kThesis, "like: right}", "like: right, spin: 1}"), "motors[1].spin: unknown key"},
      // Three motors on the Prism packet, or two not on M4 and M1.
      {std::string(kThesis) +
           "  - {name: third, output: M2, position: [0.02, 0.0], axis: [1.0, 0.0], like: left}\n",
       "firmware: the Prism firmware's packet drives exactly M4 and M1"},
      {replaced(kThesis, "output: M1", "output: M2"), "firmware: the Prism firmware's packet"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string e = errorOf(text);
    EXPECT_NE(e.find(expected), std::string::npos) << "expected '" << expected << "' in: " << e;
  }
  // The same three motors on the stock firmware are a robot.
  const std::string three =
      replaced(kThesis, "firmware: prism", "firmware: stock") +
      "  - {name: third, output: M2, position: [0.02, 0.0], axis: [1.0, 0.0], like: left}\n";
  EXPECT_EQ(errorOf(three), "");
}

}  // namespace
}  // namespace prismbot
