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
#include <string>
#include <vector>

#include "prismbot/planner/motion_model.h"

int main(int argc, char** argv) {
  using prismbot::MotorPwm;
  const std::string usage = "usage: prismbot_model_predict MODEL.yaml [PWM_0 ... PWM_m-1]...\n";
  if (argc < 2 || std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help") {
    std::fputs(usage.c_str(), argc == 2 ? stdout : stderr);
    return argc == 2 ? 0 : 2;
  }
  try {
    const auto model = prismbot::planner::loadMotionModel(argv[1]);
    const int motors = model->robot().motors;
    if ((argc - 2) % motors != 0) {
      std::fprintf(stderr, "prismbot_model_predict: %d values do not make commands of %d motors\n",
                   argc - 2, motors);
      return 2;
    }
    std::vector<MotorPwm> commands;
    for (int i = 2; i + motors <= argc; i += motors) {
      MotorPwm pwm = MotorPwm::zeros(motors);
      for (int m = 0; m < motors; ++m) {
        char* end = nullptr;
        const long v = std::strtol(argv[i + m], &end, 10);
        if (*end != '\0' || v < 0 || v > 65535) {
          std::fprintf(stderr,
                       "prismbot_model_predict: '%s' is not a PWM (a whole number 0..65535)\n",
                       argv[i + m]);
          return 2;
        }
        pwm[m] = static_cast<unsigned>(v);
      }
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
