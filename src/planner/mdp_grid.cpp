#include "prismbot/planner/mdp_grid.h"

#include <cmath>
#include <map>

namespace prismbot {
namespace planner {

std::vector<std::pair<int, double>> discretiseGaussian(double mean, double variance) {
  std::map<int, double> mass;
  const int c = static_cast<int>(std::lround(mean));
  const double r = mean - c;  // in [-0.5, 0.5]
  const int n = static_cast<int>(std::floor(mean));
  const double t = mean - n;
  if (variance <= t * (1 - t)) {
    // Linear splitting: exact mean, spread t(1 - t) >= the Gaussian's.
    if (1 - t > 0) mass[n] += 1 - t;
    if (t > 0) mass[n + 1] += t;
  } else if (variance + r * r <= 1.0) {
    // Three points around the nearest offset: exact mean and variance.
    const double up = 0.5 * (variance + r * r + r), down = 0.5 * (variance + r * r - r);
    if (down > 0) mass[c - 1] += down;
    if (1 - up - down > 0) mass[c] += 1 - up - down;
    if (up > 0) mass[c + 1] += up;
  } else {
    // Wider than a cell: the 3-point Gauss-Hermite nodes (0, +-sqrt(3) sigma;
    // weights 2/3, 1/6), each split linearly.
    const double sigma = std::sqrt(variance);
    const double node[3] = {-std::sqrt(3.0) * sigma, 0.0, std::sqrt(3.0) * sigma};
    const double weight[3] = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
    for (int k = 0; k < 3; ++k) {
      const double f = mean + node[k];
      const int f0 = static_cast<int>(std::floor(f));
      const double tf = f - f0;
      if (1 - tf > 0) mass[f0] += weight[k] * (1 - tf);
      if (tf > 0) mass[f0 + 1] += weight[k] * tf;
    }
  }
  return {mass.begin(), mass.end()};
}

SeparableStencils buildSeparableStencils(const GridSpec& g,
                                         const std::vector<StepGaussian>& actions) {
  SeparableStencils out;
  out.plane.resize(static_cast<std::size_t>(g.nh) * actions.size());
  out.heading.resize(actions.size());
  for (std::size_t a = 0; a < actions.size(); ++a) {
    const StepGaussian& step = actions[a];
    const double bin = g.headingBin();
    for (const auto& [dh, p] :
         discretiseGaussian(step.mean.z() / bin, std::pow(step.stddev.z() / bin, 2))) {
      out.heading[a].push_back({dh, p});
    }
    const double vx = std::pow(step.stddev.x(), 2), vy = std::pow(step.stddev.y(), 2);
    for (int ih = 0; ih < g.nh; ++ih) {
      const double c = std::cos(g.headingOf(ih)), s = std::sin(g.headingOf(ih));
      // The step in the world frame from the bin's centre heading, in cells.
      const double mx = (c * step.mean.x() - s * step.mean.y()) / g.cell;
      const double my = (s * step.mean.x() + c * step.mean.y()) / g.cell;
      const double wx = (c * c * vx + s * s * vy) / (g.cell * g.cell);
      const double wy = (s * s * vx + c * c * vy) / (g.cell * g.cell);
      auto& plane = out.plane[static_cast<std::size_t>(ih) * actions.size() + a];
      for (const auto& [dy, py] : discretiseGaussian(my, wy)) {
        for (const auto& [dx, px] : discretiseGaussian(mx, wx)) plane.push_back({dx, dy, px * py});
      }
    }
  }
  return out;
}

Stencils combine(const SeparableStencils& sep, int headings) {
  const std::size_t actions = sep.heading.size();
  Stencils out(static_cast<std::size_t>(headings) * actions);
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (const PlaneEntry& e : sep.plane[i]) {
      for (const HeadingEntry& h : sep.heading[i % actions]) {
        out[i].push_back({e.dx, e.dy, h.dh, e.p * h.p});
      }
    }
  }
  return out;
}

}  // namespace planner
}  // namespace prismbot
