#include "prismbot/sim/plant_solver.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/sim/sim_rig.h"
#include "prismbot/sim/solved_plant_cache.h"

namespace prismbot {
namespace sim {
namespace {

// Robot-frame step from a to b, yaw wrapped: what bag_steps measures.
Eigen::Vector3d robotFrameStep(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return Eigen::Vector3d(c * dx + s * dy, -s * dx + c * dy, wrapAngle(b.yaw - a.yaw));
}

// The frame pose at time t, linear between the frames around it (yaw by the short way).
bool poseAt(const std::vector<MocapSample>& frames, double t, Pose2D& out) {
  auto it = std::lower_bound(frames.begin(), frames.end(), t,
                             [](const MocapSample& f, double v) { return f.stamp < v; });
  if (it == frames.end()) return false;
  if (std::abs(it->stamp - t) < 1e-9) {
    out = it->pose;
    return true;
  }
  if (it == frames.begin()) return false;
  const MocapSample& b = *it;
  const MocapSample& a = *(it - 1);
  if (b.stamp - a.stamp > 0.05) return false;  // a gap: bag_steps drops the step too
  const double u = (t - a.stamp) / (b.stamp - a.stamp);
  out.x = a.pose.x + u * (b.pose.x - a.pose.x);
  out.y = a.pose.y + u * (b.pose.y - a.pose.y);
  out.yaw = wrapAngle(a.pose.yaw + u * wrapAngle(b.pose.yaw - a.pose.yaw));
  return true;
}

}  // namespace

std::vector<MeasuredCell> measureThesisWay(const PlantConfig& config, int repeats,
                                           std::uint64_t seed) {
  const std::size_t pairs = config.table.cells();
  std::vector<std::size_t> order;
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t p = 0; p < pairs; ++p) order.push_back(p);
  }
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  // The first measured step has a predecessor like every other one.
  order.insert(order.begin(), order.back());

  SimRig rig(config, seed, Pose2D{});
  const double T = config.table.stepDt(), h = config.physics_dt;
  const long per_step = std::lround(T / h);
  std::vector<MocapSample> frames;
  frames.reserve(static_cast<std::size_t>(order.size() * T * config.mocap.rate) + 16);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t p = order[k];
    rig.sendCommand(static_cast<double>(k) * T, config.table.cellPwm(p));
    for (long i = 0; i < per_step; ++i) {
      for (const MocapSample& f : rig.step()) frames.push_back(f);
    }
  }
  // Let the last frames arrive.
  for (int i = 0; i < 1000 && rig.time() < order.size() * T + 0.5; ++i) {
    for (const MocapSample& f : rig.step()) frames.push_back(f);
  }

  std::vector<Eigen::Vector3d> sum(pairs, Eigen::Vector3d::Zero()), sum_sq = sum;
  std::vector<int> count(pairs, 0);
  for (std::size_t k = 1; k < order.size(); ++k) {
    Pose2D a, b;
    if (!poseAt(frames, k * T, a) || !poseAt(frames, (k + 1) * T, b)) continue;
    const Eigen::Vector3d d = robotFrameStep(a, b);
    sum[order[k]] += d;
    sum_sq[order[k]] += d.cwiseProduct(d);
    ++count[order[k]];
  }
  std::vector<MeasuredCell> out(pairs);
  for (std::size_t p = 0; p < pairs; ++p) {
    MeasuredCell& c = out[p];
    c.cell = p;
    const MotorPwm command = config.table.cellPwm(p);
    c.pwm.assign(command.begin(), command.end());
    c.left = c.pwm[0];
    c.right = c.pwm[1];
    c.n = count[p];
    if (c.n < 2) continue;
    c.mean = sum[p] / c.n;
    const Eigen::Vector3d var =
        (sum_sq[p] - c.n * c.mean.cwiseProduct(c.mean)) / static_cast<double>(c.n - 1);
    c.std = var.cwiseMax(0.0).cwiseSqrt();
  }
  return out;
}

Reproduction compareWithTable(const MotionTable& observed,
                              const std::vector<MeasuredCell>& measured, int n) {
  Reproduction r;
  const Eigen::Vector3d floor(1e-4, 1e-4, 3e-3);  // m, m, rad: what a mean may be off regardless
  for (const MeasuredCell& c : measured) {
    const Eigen::Vector3d m = observed.cellMean(c.cell), s = observed.cellStd(c.cell);
    for (int a = 0; a < 3; ++a) {
      const double mean_limit = std::max(4.0 * s[a] / std::sqrt(n), floor[a]);
      const double spread_limit = std::max(4.0 * s[a] / std::sqrt(2.0 * (n - 1)), 1e-9);
      r.worst_mean = std::max(r.worst_mean, std::abs(c.mean[a] - m[a]) / mean_limit);
      r.worst_spread = std::max(r.worst_spread, std::abs(c.std[a] - s[a]) / spread_limit);
    }
  }
  return r;
}

void solvePlant(PlantConfig& config, const SolveOptions& options) {
  const MotionTable& observed = config.table;
  const std::vector<double>& levels = observed.levels();
  const std::size_t pairs = observed.cells();
  std::vector<Eigen::Vector3d> mean(pairs), spread(pairs);
  for (std::size_t p = 0; p < pairs; ++p) {
    mean[p] = observed.cellMean(p);
    spread[p] = observed.cellStd(p);
  }
  // Solved with the session's changes at zero: the table was measured without them.
  // What changed since (the session, a damaged leg, a wider spread) and the
  // battery's drain (the table is the robot at the charge a run starts with)
  // are not part of the observation.
  PlantConfig work = config;
  work.session = SessionConfig();
  work.legs = LegsConfig();
  work.noise.scale = 1.0;
  work.battery.enabled = false;
  auto still = [&](std::size_t p) {
    const MotorPwm pwm = observed.cellPwm(p);
    return std::all_of(pwm.begin(), pwm.end(),
                       [&](unsigned v) { return v < config.firmware.min_pwm; });
  };
  auto install = [&]() {
    work.steady = MotionTable(levels, mean, spread, observed.stepDt(), observed.motors());
    work.solve.solved = true;
  };

  // Means first, without the disturbance: each pass measures exactly what the
  // effects do to the mean (carry-over, lurch phase, battery, floor) and moves
  // the hidden mean by the difference.
  PlantConfig quiet_work;
  for (int it = 0; it < options.mean_iterations; ++it) {
    install();
    quiet_work = work;
    quiet_work.noise.enabled = false;
    const std::vector<MeasuredCell> m =
        measureThesisWay(quiet_work, options.mean_repeats, options.seed);
    for (std::size_t p = 0; p < pairs; ++p) {
      if (still(p) || m[p].n < 2) continue;
      mean[p] += observed.cellMean(p) - m[p].mean;
    }
  }
  // Then the spreads, with the disturbance: each pass adds the missing variance
  // (what jitter, calibration, carry-over and the other axes add is kept).
  std::vector<MeasuredCell> last;
  for (int it = 0; it <= options.spread_iterations; ++it) {
    install();
    // The last pass is the check, on draws the solve never saw.
    const bool check = it == options.spread_iterations;
    last = measureThesisWay(work, options.spread_repeats, options.seed + (check ? 2 : 1));
    if (check) break;
    for (std::size_t p = 0; p < pairs; ++p) {
      if (last[p].n < 2) continue;
      const Eigen::Vector3d obs = observed.cellStd(p);
      const Eigen::Vector3d var = spread[p].cwiseProduct(spread[p]) + obs.cwiseProduct(obs) -
                                  last[p].std.cwiseProduct(last[p].std);
      // Never below a tenth of the observed spread: what cannot be reached shows in the check.
      spread[p] = var.cwiseMax(0.01 * obs.cwiseProduct(obs)).cwiseSqrt();
    }
  }
  const Reproduction r = compareWithTable(observed, last, options.criterion_repeats);
  config.steady = work.steady;
  config.solve.solved = true;
  config.solve.repeats = options.criterion_repeats;
  static_cast<Reproduction&>(config.solve) = r;
}

PlantConfig loadSolvedPlant(const std::string& file, const std::vector<std::string>& disabled) {
  PlantConfig c = loadPlantConfig(file);
  for (const std::string& e : disabled) disableEffect(c, e);
  const std::string kept = solvedPlantCacheFile(file, disabled);
  if (readSolvedPlant(kept, c)) return c;
  solvePlant(c);
  writeSolvedPlant(kept, c);
  return c;
}

}  // namespace sim
}  // namespace prismbot
