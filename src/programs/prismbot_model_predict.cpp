// prismbot_model_predict: what a model file (prismbot-model/1) predicts for
// commands, as the planner reads it: one line per command,
//   pwm_0 ... pwm_(m-1) mean_dx mean_dy mean_dyaw std_dx std_dy std_dyaw   (m, m, rad)
// for a robot of m motors (the model's robot.motors; 2 when not recorded).
// Commands are given as m whole numbers each; with none, the model's measured
// commands (a table's cells). For checking a fit by hand and for the test that
// holds Python's writer and C++'s reader to one format.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/planner/motion_model.h"

int main(int argc, char** argv) {
  using prismbot::MotorPwm;
  const std::string usage = "usage: prismbot_model_predict MODEL.yaml [PWM_0 ... PWM_m-1]...\n";
  std::string model_file;
  std::vector<unsigned> values;  // PWMs, m to a command
  prismbot::CommandLine cl(usage);
  cl.positional([&](const std::string& v) {
    if (model_file.empty()) {
      model_file = v;
    } else {
      values.push_back(static_cast<unsigned>(prismbot::wholeNumber("a PWM", v, 0, 65535)));
    }
  });
  try {
    if (!cl.parse(argc, argv)) return 0;
    if (model_file.empty()) throw std::invalid_argument("a model file is required (see --help)");
    const auto model = prismbot::planner::loadMotionModel(model_file);
    const int motors = model->robot().motors;
    if (values.size() % static_cast<std::size_t>(motors) != 0) {
      std::fprintf(stderr, "prismbot_model_predict: %zu values do not make commands of %d motors\n",
                   values.size(), motors);
      return 2;
    }
    std::vector<MotorPwm> commands;
    for (std::size_t i = 0; i < values.size(); i += static_cast<std::size_t>(motors)) {
      MotorPwm pwm = MotorPwm::zeros(motors);
      for (int m = 0; m < motors; ++m) pwm[m] = values[i + static_cast<std::size_t>(m)];
      commands.push_back(pwm);
    }
    if (commands.empty()) commands = model->measuredPairs();
    std::printf("# %s, %s, dt %g s, robot %s, %d motors\n", model->file().c_str(),
                model->kind().c_str(), model->dt(),
                model->robot().name.empty() ? "(not recorded)" : model->robot().name.c_str(),
                motors);
    for (const MotorPwm& p : commands) {
      const prismbot::planner::StepGaussian g = model->predict(p);
      for (unsigned v : p) std::printf("%u ", v);
      std::printf("%.9g %.9g %.9g %.9g %.9g %.9g\n", g.mean[0], g.mean[1], g.mean[2], g.stddev[0],
                  g.stddev[1], g.stddev[2]);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prismbot_model_predict: %s\n", e.what());
    return 1;
  }
  return 0;
}
