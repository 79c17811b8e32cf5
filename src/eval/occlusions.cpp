#include "prismbot/eval/occlusions.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace prismbot {
namespace eval {
namespace {

const double kTrackedAround = 0.5;  // s of tracking at least before each occlusion

}  // namespace

void validate(const OcclusionSpec& o) {
  if (!std::isfinite(o.duration) || o.duration < 0)
    throw std::invalid_argument("occlusion duration: must be >= 0 s");
  if (o.duration > 0 && !(o.interval >= o.duration + 2 * kTrackedAround))
    throw std::invalid_argument("occlusion interval: must be at least the duration + 1 s");
}

std::vector<std::pair<double, double>> occlusionWindows(const OcclusionSpec& o, double until,
                                                        std::uint64_t seed) {
  validate(o);
  std::vector<std::pair<double, double>> windows;
  if (o.duration <= 0) return windows;
  std::mt19937_64 rng(seed * 2654435761ull + 0x6f63636cull);
  std::uniform_real_distribution<double> where(kTrackedAround,
                                               o.interval - o.duration - kTrackedAround);
  for (double base = 0; base + o.interval <= until + o.interval; base += o.interval) {
    const double start = base + where(rng);
    if (start + o.duration > until) break;
    windows.emplace_back(start, start + o.duration);
  }
  return windows;
}

}  // namespace eval
}  // namespace prismbot
