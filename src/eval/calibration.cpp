#include "prismbot/eval/calibration.h"

#include <random>

#include "prismbot/sim/sim_rig.h"

namespace prismbot {
namespace eval {

planner::BodyCalibration calibrateOnPlant(const sim::PlantConfig& plant,
                                          const planner::MotionModel& model, std::uint64_t seed,
                                          const planner::CalibrationDesign& design) {
  const std::vector<MotorPwm> commands = planner::calibrationCommands(model, design);
  // Set down anywhere near the middle of the floor, facing anywhere.
  std::mt19937_64 rng(seed * 104729 + 3);
  std::uniform_real_distribution<double> place(-0.05, 0.05), turn(-M_PI, M_PI);
  sim::SimRig rig(plant, seed, Pose2D{place(rng), place(rng), turn(rng)});
  const double dt = model.dt();
  std::vector<planner::CalibrationStep> steps;
  const std::size_t n = commands.size();
  Pose2D last;
  std::size_t boundary = 0;  // the next step boundary, at boundary * dt
  while (boundary <= n) {
    for (const sim::MocapSample& f : rig.step()) {
      // The first pose exposed at or after a boundary ends one step and starts the next.
      if (boundary > n || f.stamp + 1e-9 < static_cast<double>(boundary) * dt) continue;
      if (boundary > 0) {
        const Pose2D d = stepBetween(last, f.pose);
        steps.push_back({commands[boundary - 1], Eigen::Vector3d(d.x, d.y, d.yaw)});
      }
      last = f.pose;
      rig.sendCommand(rig.time(),
                      boundary < n ? commands[boundary] : MotorPwm::zeros(commands[0].motors()));
      ++boundary;
    }
  }
  return planner::calibrateBody(model, steps);
}

}  // namespace eval
}  // namespace prismbot
