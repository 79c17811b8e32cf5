// prismbot_calibrate_body: the rig calibration at the start of a session
// (planner/body_calibration.h): the rigid body's heading offset against the
// learned model's frame, with its uncertainty, as YAML on stdout.
//   --model FILE    the model the session's controllers use (prismbot-model/1)
//   --steps FILE    the observed steps, CSV "pwm,dx,dy,dyaw" (pwm: the
//                   command as MotorPwm writes it, e.g. 30000/30000; m, m,
//                   rad in the tracked body frame at the step's start), as
//                   scripts/calibrate_body writes them from a calibration bag
//   --plant FILE    or: run the calibration on this simulated robot
//   --seed K        its seed [1]
//   --design-steps N  held commands of the design [40]
//   --print-design  print the design as the collector's commands file (and the
//                   repeats to collect it with), and exit
#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/common/command_line.h"
#include "prismbot/eval/calibration.h"
#include "prismbot/planner/body_calibration.h"
#include "prismbot/sim/plant_config.h"
#include "prismbot/sim/plant_solver.h"

namespace {

const char* kUsage =
    "usage: prismbot_calibrate_body --model FILE (--steps CSV | --plant FILE [--seed K])\n"
    "                               [--design-steps N] [--print-design]\n"
    "The rigid body's heading offset against the model's frame, with its uncertainty (YAML).\n";

prismbot::MotorPwm parseCommand(const std::string& text, int motors, const std::string& where) {
  std::vector<unsigned> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, '/')) {
    std::size_t used = 0;
    const long x = std::stol(part, &used);
    if (used != part.size() || x < 0 || x > 65535)
      throw std::invalid_argument(where + ": '" + part + "' is not a PWM");
    v.push_back(static_cast<unsigned>(x));
  }
  if (static_cast<int>(v.size()) != motors) {
    throw std::invalid_argument(where + ": '" + text + "' has " + std::to_string(v.size()) +
                                " PWMs; the model's robot has " + std::to_string(motors) +
                                " motors");
  }
  prismbot::MotorPwm pwm = prismbot::MotorPwm::zeros(motors);
  for (int i = 0; i < motors; ++i) pwm[i] = v[static_cast<std::size_t>(i)];
  return pwm;
}

std::vector<prismbot::planner::CalibrationStep> readSteps(const std::string& file, int motors) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("--steps: cannot read " + file);
  std::vector<prismbot::planner::CalibrationStep> steps;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line.rfind("pwm", 0) == 0) continue;  // the header
    const std::string where = file + ":" + std::to_string(n);
    std::stringstream row(line);
    std::string cell[4];
    for (std::string& c : cell) {
      if (!std::getline(row, c, ',')) throw std::invalid_argument(where + ": needs pwm,dx,dy,dyaw");
    }
    prismbot::planner::CalibrationStep s;
    s.command = parseCommand(cell[0], motors, where);
    try {
      s.step = Eigen::Vector3d(std::stod(cell[1]), std::stod(cell[2]), std::stod(cell[3]));
    } catch (const std::exception&) {
      throw std::invalid_argument(where + ": dx, dy, dyaw must be numbers");
    }
    steps.push_back(s);
  }
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  std::string model_file, steps_file, plant_file;
  std::uint64_t seed = 1;
  planner::CalibrationDesign design;
  bool print_design = false;
  try {
    CommandLine cl(kUsage);
    cl.option("--model", model_file)
        .option("--steps", steps_file)
        .option("--plant", plant_file)
        .option("--seed",
                [&](const std::string& v) {
                  seed = static_cast<std::uint64_t>(wholeNumber("--seed", v, 0, 1LL << 53));
                })
        .option("--design-steps",
                [&](const std::string& v) {
                  design.steps = static_cast<int>(wholeNumber("--design-steps", v, 1, 100000));
                })
        .flag("--print-design", [&] { print_design = true; });
    if (!cl.parse(argc, argv)) return 0;
    if (model_file.empty()) throw std::invalid_argument("--model FILE is required");
    const auto model = planner::loadMotionModel(model_file);
    if (print_design) {
      // The collector's commands file: its distinct commands, each sent `repeats` times.
      const std::vector<MotorPwm> all = planner::calibrationCommands(*model, design);
      std::vector<MotorPwm> distinct;
      for (const MotorPwm& c : all) {
        if (std::find(distinct.begin(), distinct.end(), c) == distinct.end()) distinct.push_back(c);
      }
      const std::size_t repeats = (all.size() + distinct.size() - 1) / distinct.size();
      std::cout << "# prismbot_calibrate_body's design for " << model_file << ": collect it with "
                << "repeats:=" << repeats << " (" << repeats * distinct.size() * model->dt()
                << " s of robot time)\n";
      for (const MotorPwm& c : distinct) {
        for (int m = 0; m < c.motors(); ++m) std::cout << (m ? " " : "") << c[m];
        std::cout << "\n";
      }
      return 0;
    }
    if (steps_file.empty() == plant_file.empty())
      throw std::invalid_argument("give one of --steps CSV or --plant FILE");
    planner::BodyCalibration c;
    if (!steps_file.empty()) {
      c = planner::calibrateBody(*model, readSteps(steps_file, model->robot().motors));
    } else {
      const sim::PlantConfig plant = sim::loadSolvedPlant(plant_file, {});
      c = eval::calibrateOnPlant(plant, *model, seed, design);
    }
    std::cout << planner::toYaml(c);
  } catch (const std::exception& e) {
    std::cerr << "prismbot_calibrate_body: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
