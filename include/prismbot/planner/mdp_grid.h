// The planner's state discretisation and its transitions.
//
// States: a grid of nx x ny cells of `cell` metres in the world frame, placed
// around the robot at each solve, times nh heading bins over [-pi, pi). Because
// a learned step depends only on the PWM pair and the robot frame, the
// distribution of the successor's offset in cells depends only on the heading
// bin and the action: one stencil per (heading, action) serves every position.
//
// A stencil comes from the model's Gaussian. The step's world-frame mean and
// the marginal variances of its world x, y and its turn (from the bin's centre
// heading, in cells and bins) are each put on the fewest neighbouring integer
// offsets that hold the exact mean: two (linear splitting) when the Gaussian
// is narrower than the splitting's own spread t(1 - t), else three that hold
// the exact variance as well; a Gaussian wider than a cell is sampled at its
// 3-point Gauss-Hermite nodes, each split linearly. The stencil is the product
// of the three axes: a plane kernel (x, y; per heading bin and action) and a
// turn kernel (per action, the same for every bin). So each stencil's mass is
// exactly 1, its mean is the step's mean, and its spread is the step's
// wherever the grid can hold it (the x-y correlation of a rotated step is
// dropped; it is far below a cell for the learned steps). The fast solver
// uses the two factors; the merged 3-D stencil is their product.
//
// Edges: a successor beyond the grid is clamped to the nearest edge cell (the
// mass stays in the grid; the planner keeps the robot well inside the window,
// and the edge cells carry the path cost of where they are).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "prismbot/common/pose2d.h"
#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace planner {

struct GridSpec {
  int nx = 41, ny = 41, nh = 36;
  double cell = 0.006;                    // m
  double origin_x = 0.0, origin_y = 0.0;  // world position of cell (0, 0)'s centre, m

  int states() const { return nx * ny * nh; }
  int index(int ix, int iy, int ih) const { return (ih * ny + iy) * nx + ix; }
  double headingOf(int ih) const { return -M_PI + (ih + 0.5) * 2.0 * M_PI / nh; }
  double headingBin() const { return 2.0 * M_PI / nh; }
  // The bin a heading (rad, any turn) falls in.
  int binOf(double yaw) const {
    return std::clamp(static_cast<int>(std::floor((wrapAngle(yaw) + M_PI) / headingBin())), 0,
                      nh - 1);
  }
};

struct StencilEntry {
  int dx, dy, dh;  // cell and heading-bin offsets
  double p;
};

// stencils[ih * actions + a]
using Stencils = std::vector<std::vector<StencilEntry>>;

struct PlaneEntry {
  int dx, dy;  // cell offsets
  double p;
};
struct HeadingEntry {
  int dh;  // heading-bin offset
  double p;
};
struct SeparableStencils {
  std::vector<std::vector<PlaneEntry>> plane;      // [ih * actions + a]
  std::vector<std::vector<HeadingEntry>> heading;  // [a]
  int actions() const { return static_cast<int>(heading.size()); }
};

// A 1-D Gaussian N(mean, variance), in cells, as mass on integer offsets (see above).
std::vector<std::pair<int, double>> discretiseGaussian(double mean, double variance);

SeparableStencils buildSeparableStencils(const GridSpec& grid,
                                         const std::vector<StepGaussian>& actions);
// The merged 3-D stencils: the product of the plane and heading kernels.
Stencils combine(const SeparableStencils& separable, int headings);
inline Stencils buildStencils(const GridSpec& grid, const std::vector<StepGaussian>& actions) {
  return combine(buildSeparableStencils(grid, actions), grid.nh);
}

// The successor of (ix, iy, ih) under a stencil entry, with the edge clamp;
// heading wraps around.
inline int successor(const GridSpec& g, int ix, int iy, int ih, const StencilEntry& e) {
  int x = ix + e.dx, y = iy + e.dy, h = (ih + e.dh) % g.nh;
  if (h < 0) h += g.nh;
  x = x < 0 ? 0 : (x >= g.nx ? g.nx - 1 : x);
  y = y < 0 ? 0 : (y >= g.ny ? g.ny - 1 : y);
  return g.index(x, y, h);
}

}  // namespace planner
}  // namespace prismbot
