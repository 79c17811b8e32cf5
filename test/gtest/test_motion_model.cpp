#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "prismbot/common/yaml_fields.h"
#include "prismbot/planner/motion_model.h"
#include "test_files.h"

using namespace prismbot;
using namespace prismbot::planner;

namespace {

std::string modelDir() { return std::string(PRISMBOT_CONFIG_DIR) + "/models/"; }

// Thesis Table 5.1 from data/thesis, SI: the independent expectation.
std::map<std::pair<unsigned, unsigned>, std::pair<Eigen::Vector3d, Eigen::Vector3d>> thesisTable() {
  std::ifstream in(std::string(PRISMBOT_DATA_DIR) + "/thesis/prism_bot_gaussian_table_5_1.csv");
  std::string line;
  std::getline(in, line);
  std::map<std::pair<unsigned, unsigned>, std::pair<Eigen::Vector3d, Eigen::Vector3d>> t;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    double l, r, a, b, c, d, e, g;
    f >> l >> r >> a >> b >> c >> d >> e >> g;
    t[{static_cast<unsigned>(l), static_cast<unsigned>(r)}] = {
        Eigen::Vector3d(a * 1e-3, c * 1e-3, e), Eigen::Vector3d(b * 1e-3, d * 1e-3, g)};
  }
  return t;
}

using test_files::replaced;

const char* const kTinyNetwork =
    "format: prismbot-model/1\nkind: mlp\ndt: 0.5\noutputs: [dx, dy, dyaw]\n"
    "input_scale: 1.0e-4\nlayers:\n"
    "  - {activation: tanh, weights: [[1.0, -1.0]], bias: [0.0]}\n"
    "  - {activation: linear, weights: [[2.0], [0.0], [1.0]], bias: [0.1, 0.0, 0.0]}\n"
    "residual_std: [0.001, 0.002, 0.003]\n";

std::string errorOf(const std::string& text, double expected_dt = 0.0) {
  return test_files::yamlErrorOf(
      "variant.yaml", text, [&](const std::string& path) { loadMotionModel(path, expected_dt); });
}

}  // namespace

TEST(MotionModel, ShippedTableIsTable51AtItsMeasuredPairs) {
  const auto model = loadMotionModel(modelDir() + "recovered_table_5_1_gaussian_table.yaml", 0.5);
  EXPECT_EQ(model->kind(), "gaussian_table");
  EXPECT_FALSE(model->answersAnyPair());
  const auto thesis = thesisTable();
  ASSERT_EQ(model->measuredPairs().size(), thesis.size());
  for (const MotorPwm& p : model->measuredPairs()) {
    const auto& [mean, sd] = thesis.at({p[0], p[1]});
    const StepGaussian g = model->predict(p);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(g.mean[a], mean[a], std::max(a < 2 ? 3e-4 : 0.0, 4 * sd[a] / std::sqrt(200.0)));
      EXPECT_NEAR(g.stddev[a], sd[a], 0.2 * sd[a]);
    }
  }
  EXPECT_THROW(model->predict(MotorPwm{25000, 25000}), std::out_of_range);
}

TEST(MotionModel, ShippedNetworkAnswersEveryPair) {
  const auto model = loadMotionModel(modelDir() + "recovered_table_5_1_mlp.yaml", 0.5);
  EXPECT_TRUE(model->answersAnyPair());
  const auto thesis = thesisTable();
  for (const auto& [pair, ms] : thesis) {
    const StepGaussian g = model->predict(MotorPwm{pair.first, pair.second});
    EXPECT_NEAR(g.mean.x(), ms.first.x(), 3e-4) << pair.first << "," << pair.second;
    EXPECT_NEAR(g.mean.y(), ms.first.y(), 3e-4) << pair.first << "," << pair.second;
    EXPECT_NEAR(g.mean.z(), ms.first.z(), 0.01) << pair.first << "," << pair.second;
    EXPECT_GT(g.stddev.minCoeff(), 0.0);
  }
  // Between measured pairs it is finite and between its neighbours' forward steps.
  const double mid = model->predict(MotorPwm{25000, 25000}).mean.x();
  EXPECT_GT(mid, thesis.at({20000, 20000}).first.x() - 1e-3);
  EXPECT_LT(mid, thesis.at({30000, 30000}).first.x() + 1e-3);
}

TEST(MotionModel, NetworkEvaluatesAsComputedByHand) {
  const auto model = loadMotionModel(test_files::write("tiny.yaml", kTinyNetwork));
  const StepGaussian g = model->predict(MotorPwm{10000, 0});  // input (1, 0): hidden tanh(1)
  EXPECT_NEAR(g.mean.x(), 2 * std::tanh(1.0) + 0.1, 1e-12);
  EXPECT_NEAR(g.mean.y(), 0.0, 1e-12);
  EXPECT_NEAR(g.mean.z(), std::tanh(1.0), 1e-12);
  EXPECT_NEAR(model->predict(MotorPwm{5000, 20000}).mean.z(), std::tanh(0.5 - 2.0), 1e-12);
  EXPECT_EQ(g.stddev, Eigen::Vector3d(0.001, 0.002, 0.003));
}

TEST(MotionModel, BadFilesNameTheFileAndField) {
  const std::string tiny = kTinyNetwork;
  std::string e = errorOf(replaced(tiny, "prismbot-model/1", "prismbot-model/2"));
  EXPECT_NE(e.find("variant.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("format"), std::string::npos) << e;
  e = errorOf(tiny, 0.25);
  EXPECT_NE(e.find("dt: is 0.5 s but the controller steps every 0.25 s"), std::string::npos) << e;
  e = errorOf(replaced(tiny, "[[1.0, -1.0]]", "[[1.0, .nan]]"));
  EXPECT_NE(e.find("layers[0].weights[0][1]"), std::string::npos) << e;
  e = errorOf(replaced(tiny, "[[1.0, -1.0]]", "[[1.0, -1.0, 3.0]]"));
  EXPECT_NE(e.find("layers[0].weights[0]: has 3 weights"), std::string::npos) << e;
  e = errorOf(replaced(tiny, "bias: [0.1, 0.0, 0.0]", "bias: [0.1, 0.0]"));
  EXPECT_NE(e.find("layers[1].bias"), std::string::npos) << e;
  e = errorOf(replaced(tiny, "activation: linear", "activation: tanh"));
  EXPECT_NE(e.find("the last layer must be linear"), std::string::npos) << e;
  e = errorOf(replaced(tiny, "residual_std: [0.001, 0.002, 0.003]\n", ""));
  EXPECT_NE(e.find("residual_std: missing"), std::string::npos) << e;
  e = errorOf(replaced(tiny, "kind: mlp", "kind: gp"));
  EXPECT_NE(e.find("kind: must be gaussian_table, mlp or gaussian_process"), std::string::npos)
      << e;
  EXPECT_THROW(loadMotionModel("/nonexistent/model.yaml"), YamlError);
}

TEST(MotionModel, AModelForAnotherRobotIsNamedAndOneForOtherMotorsRefused) {
  const auto old = loadMotionModel(test_files::write("anonymous.yaml", kTinyNetwork));
  EXPECT_EQ(robotMismatch(*old, "prismbot"), "");  // older files say nothing: no warning
  const std::string other = test_files::write(
      "other_robot.yaml", std::string(kTinyNetwork) + "robot: {name: bot7, motors: 2}\n");
  const auto m = loadMotionModel(other);
  EXPECT_EQ(m->robot().name, "bot7");
  EXPECT_EQ(robotMismatch(*m, "bot7"), "");
  EXPECT_EQ(
      robotMismatch(*m, "prismbot"),
      other + " was fitted on robot 'bot7', not on 'prismbot': it predicts that robot's motion");
  // A network of two inputs cannot be a four-motor robot's: named at its first layer.
  EXPECT_NE(errorOf(std::string(kTinyNetwork) + "robot: {name: quad, motors: 4}\n")
                .find("layers[0].weights[0]: has 2 weights; the layer's input has 4"),
            std::string::npos);
  EXPECT_NE(errorOf(std::string(kTinyNetwork) + "robot: {name: quad, motors: 5}\n")
                .find("robot.motors: must be"),
            std::string::npos);
  // One of four inputs loads; the controller of a two-motor robot refuses it.
  const std::string quad = test_files::write(
      "four_motors.yaml",
      "format: prismbot-model/1\nkind: mlp\ndt: 0.5\noutputs: [dx, dy, dyaw]\n"
      "input_scale: 1.0e-4\nrobot: {name: quad, motors: 4}\nlayers:\n"
      "  - {activation: linear, weights: [[1, 0, 0, 0], [0, 2, 0, 0], [0, 0, 0, 3]],"
      " bias: [0, 0, 0]}\n"
      "residual_std: [0.001, 0.002, 0.003]\n");
  const auto four = loadMotionModel(quad);
  EXPECT_EQ(four->robot().motors, 4);
  // By hand: (1e-4 * 10000, 2e-4 * 20000, 3e-4 * 30000).
  const StepGaussian g = four->predict(MotorPwm{10000, 20000, 0, 30000});
  EXPECT_NEAR(g.mean[0], 1.0, 1e-12);
  EXPECT_NEAR(g.mean[1], 4.0, 1e-12);
  EXPECT_NEAR(g.mean[2], 9.0, 1e-12);
  EXPECT_THROW(four->predict(MotorPwm{10000, 20000}), std::out_of_range);
  EXPECT_EQ(motorCountMismatch(*four, 4), "");
  EXPECT_EQ(motorCountMismatch(*four, 2),
            quad + " is a model of a 4-motor robot; this robot has 2 motors");
  EXPECT_EQ(motorCountMismatch(*old, 2), "");  // files without robot: are two-motor models
}
