// Commands between the levels a model was fitted on, for the planner. A table
// answers only at its measured commands, and a network fitted on a grid has
// seen only the grid's (between them it answers by a smooth fit it was never
// checked on: the four-motor network stalls there). A command between the
// levels gets the multilinear interpolation of the model's Gaussians at the
// grid commands around it, its means and its standard deviations each, by the
// function the simulator's plant reads its table with between levels
// (common/level_interpolation.h). The thesis measured no command between its levels, so
// on the real robot this is an assumption until a collection at the new levels
// checks it; it is safest between two levels that both move the robot.
#pragma once

#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace planner {

struct PlannedActions {
  std::vector<MotorPwm> commands;
  std::vector<StepGaussian> steps;  // one per command
};

// The grid over `levels` (the model's, ascending) and `between` (levels to
// add, each strictly inside the range of `levels` and none of them), in
// levelGrid order, with each command's step: the model's own at the grid's
// commands, interpolated between them. Throws std::invalid_argument saying
// which level is wrong; the model's own std::out_of_range for a grid command
// it cannot answer.
PlannedActions betweenLevels(const MotionModel& model, const std::vector<double>& levels,
                             const std::vector<double>& between, int motors);

}  // namespace planner
}  // namespace prismbot
