// prismbot_model_predict: what a model file (prismbot-model/1) predicts for
// PWM pairs, as the planner reads it: one line per pair,
//   left right mean_dx mean_dy mean_dyaw std_dx std_dy std_dyaw   (m, m, rad)
// With no pairs, the model's measured pairs (a table's cells). For checking a
// fit by hand and for the test that holds Python's writer and C++'s reader to
// one format.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "prismbot/planner/motion_model.h"

int main(int argc, char** argv) {
  using prismbot::MotorPwm;
  const std::string usage = "usage: prismbot_model_predict MODEL.yaml [LEFT RIGHT]...\n";
  if (argc < 2 || argc % 2 != 0 || std::string(argv[1]) == "-h" ||
      std::string(argv[1]) == "--help") {
    std::fputs(usage.c_str(), argc == 2 ? stdout : stderr);
    return argc == 2 ? 0 : 2;
  }
  try {
    const auto model = prismbot::planner::loadMotionModel(argv[1]);
    std::vector<MotorPwm> pairs;
    for (int i = 2; i + 1 < argc; i += 2) {
      char* end_left = nullptr;
      char* end_right = nullptr;
      const long left = std::strtol(argv[i], &end_left, 10);
      const long right = std::strtol(argv[i + 1], &end_right, 10);
      if (*end_left != '\0' || *end_right != '\0' || left < 0 || left > 65535 || right < 0 ||
          right > 65535) {
        std::fprintf(stderr,
                     "prismbot_model_predict: '%s %s' is not a PWM pair (whole numbers 0..65535)\n",
                     argv[i], argv[i + 1]);
        return 2;
      }
      pairs.push_back(MotorPwm{static_cast<unsigned>(left), static_cast<unsigned>(right)});
    }
    if (pairs.empty()) pairs = model->measuredPairs();
    std::printf("# %s, %s, dt %g s, robot %s\n", model->file().c_str(), model->kind().c_str(),
                model->dt(),
                model->robot().name.empty() ? "(not recorded)" : model->robot().name.c_str());
    for (const MotorPwm& p : pairs) {
      const prismbot::planner::StepGaussian g = model->predict(p);
      std::printf("%u %u %.9g %.9g %.9g %.9g %.9g %.9g\n", p.left, p.right, g.mean[0], g.mean[1],
                  g.mean[2], g.stddev[0], g.stddev[1], g.stddev[2]);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "prismbot_model_predict: %s\n", e.what());
    return 1;
  }
  return 0;
}
