// The actions a planner plans over when the model offers too many (a robot of
// three or four motors has 64 or 256 commands on a grid of four levels, and
// a solve's time grows with the action count): the ones whose predicted mean
// steps cover what the robot can do, picked by farthest-point sampling in the
// space of steps (dx, dy, dyaw), each axis in units of its spread over all
// the actions, so that a turn of a tenth of a radian weighs like the
// corresponding share of the travel.
#pragma once

#include <cstddef>
#include <vector>

#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace planner {

// Indices into `steps` of `count` actions (all of them when count is 0 or at
// least their number), in the order picked: first the action that travels
// farthest, then each time the one farthest from every action picked so far
// (ties: the lower index). Deterministic.
std::vector<std::size_t> coveringActions(const std::vector<StepGaussian>& steps, std::size_t count);

}  // namespace planner
}  // namespace prismbot
