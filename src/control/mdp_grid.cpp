#include "prismbot/control/mdp_grid.h"

#include <cmath>
#include <map>
#include <tuple>

namespace prismbot {
namespace control {

Stencils buildStencils(const GridSpec& g, const std::vector<StepGaussian>& actions) {
  // 3-point Gauss-Hermite for a standard normal: nodes 0, +-sqrt(3); weights 2/3, 1/6.
  const double node[3] = {-std::sqrt(3.0), 0.0, std::sqrt(3.0)};
  const double weight[3] = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
  Stencils out(static_cast<std::size_t>(g.nh) * actions.size());
  for (int ih = 0; ih < g.nh; ++ih) {
    const double heading = g.headingOf(ih);
    const double c = std::cos(heading), s = std::sin(heading);
    for (std::size_t a = 0; a < actions.size(); ++a) {
      std::map<std::tuple<int, int, int>, double> mass;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d d =
                actions[a].mean +
                Eigen::Vector3d(node[i], node[j], node[k]).cwiseProduct(actions[a].stddev);
            const double w = weight[i] * weight[j] * weight[k];
            // Offsets in cells and bins from the start cell's centre.
            const double fx = (c * d.x() - s * d.y()) / g.cell;
            const double fy = (s * d.x() + c * d.y()) / g.cell;
            const double fh = d.z() / g.headingBin();
            const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
            const int h0 = static_cast<int>(std::floor(fh));
            const double tx = fx - x0, ty = fy - y0, th = fh - h0;
            for (int bx = 0; bx < 2; ++bx) {
              for (int by = 0; by < 2; ++by) {
                for (int bh = 0; bh < 2; ++bh) {
                  const double p = w * (bx ? tx : 1 - tx) * (by ? ty : 1 - ty) * (bh ? th : 1 - th);
                  if (p > 0.0) mass[{x0 + bx, y0 + by, h0 + bh}] += p;
                }
              }
            }
          }
        }
      }
      auto& stencil = out[static_cast<std::size_t>(ih) * actions.size() + a];
      for (const auto& [offset, p] : mass) {
        stencil.push_back({std::get<0>(offset), std::get<1>(offset), std::get<2>(offset), p});
      }
    }
  }
  return out;
}

}  // namespace control
}  // namespace prismbot
