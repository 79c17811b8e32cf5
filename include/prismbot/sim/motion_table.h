// The measured motion of one control step as a continuous function of the PWM
// pair: bilinear interpolation between the pairs of a Gaussian table (thesis
// Table 5.1), in the robot frame at the step's start, SI units.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace prismbot {
namespace sim {

class MotionTable {
 public:
  // levels: ascending PWM levels shared by both motors (at least two).
  // mean/std: levels.size()^2 entries, index left * n + right; each (dx m, dy m, dyaw rad).
  MotionTable(std::vector<double> levels, std::vector<Eigen::Vector3d> mean,
              std::vector<Eigen::Vector3d> std, double step_dt);
  MotionTable() = default;

  // PWM outside the measured range is clamped to it: the table says nothing beyond.
  Eigen::Vector3d mean(double left, double right) const;
  Eigen::Vector3d stddev(double left, double right) const;

  double stepDt() const { return step_dt_; }
  const std::vector<double>& levels() const { return levels_; }
  double maxLevel() const { return levels_.back(); }

 private:
  Eigen::Vector3d interpolate(const std::vector<Eigen::Vector3d>& grid, double left,
                              double right) const;
  std::vector<double> levels_;
  std::vector<Eigen::Vector3d> mean_;
  std::vector<Eigen::Vector3d> std_;
  double step_dt_ = 0.5;
};

}  // namespace sim
}  // namespace prismbot
