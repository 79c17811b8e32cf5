// The planner's state discretisation and its transitions.
//
// States: a grid of nx x ny cells of `cell` metres in the world frame, placed
// around the robot at each solve, times nh heading bins over [-pi, pi). Because
// a learned step depends only on the PWM pair and the robot frame, the
// distribution of the successor's offset in cells depends only on the heading
// bin and the action: one stencil per (heading, action) serves every position.
//
// A stencil comes from the model's Gaussian: the step's (dx, dy, dyaw) is
// sampled at the 3-point Gauss-Hermite nodes of each axis (27 points, weights
// from the normal distribution), each point's displacement is taken from the
// bin's centre heading into the world frame, and its mass is split bilinearly
// over the four neighbouring cells and linearly over the two neighbouring
// heading bins. Entries that land on the same offset are merged. So each
// stencil's mass is exactly 1, and its mean is the step's mean.
//
// Edges: a successor beyond the grid is clamped to the nearest edge cell (the
// mass stays in the grid; the planner keeps the robot well inside the window,
// and the edge cells carry the path cost of where they are).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "prismbot/control/motion_model.h"

namespace prismbot {
namespace control {

struct GridSpec {
  int nx = 41, ny = 41, nh = 36;
  double cell = 0.006;                    // m
  double origin_x = 0.0, origin_y = 0.0;  // world position of cell (0, 0)'s centre, m

  int states() const { return nx * ny * nh; }
  int index(int ix, int iy, int ih) const { return (ih * ny + iy) * nx + ix; }
  double headingOf(int ih) const { return -M_PI + (ih + 0.5) * 2.0 * M_PI / nh; }
  double headingBin() const { return 2.0 * M_PI / nh; }
};

struct StencilEntry {
  int dx, dy, dh;  // cell and heading-bin offsets
  double p;
};

// stencils[ih * actions + a]
using Stencils = std::vector<std::vector<StencilEntry>>;

Stencils buildStencils(const GridSpec& grid, const std::vector<StepGaussian>& actions);

// The successor of (ix, iy, ih) under a stencil entry, with the edge clamp;
// heading wraps around.
inline int successor(const GridSpec& g, int ix, int iy, int ih, const StencilEntry& e) {
  int x = ix + e.dx, y = iy + e.dy, h = (ih + e.dh) % g.nh;
  if (h < 0) h += g.nh;
  x = x < 0 ? 0 : (x >= g.nx ? g.nx - 1 : x);
  y = y < 0 ? 0 : (y >= g.ny ? g.ny - 1 : y);
  return g.index(x, y, h);
}

}  // namespace control
}  // namespace prismbot
