// Multilinear interpolation over a grid of PWM levels shared by every motor:
// the one rule by which a Gaussian table is read between its levels, by the
// simulator's plant (sim/motion_table.h) and by the planner's commands between
// a model's levels (planner/between_levels.h).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace prismbot {

// grid: levels.size()^motors values in levelGrid order (motor 0's level the
// slowest to change); pwm: motors values, each clamped to the levels' range.
// levels: ascending, at least two (the caller checks).
Eigen::Vector3d interpolateOnLevels(const std::vector<double>& levels, int motors,
                                    const std::vector<Eigen::Vector3d>& grid, const double* pwm);

}  // namespace prismbot
