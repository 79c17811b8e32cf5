// A system-identification run: every command of a grid (each motor at each level), each held for
// one control step, in a shuffled order, repeated. Near the edge of the tracked area it steers the
// robot back to the centre instead, marking those steps as not for fitting, and retries the pair it
// skipped later.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/common/pose2d.h"

namespace prismbot {
namespace collect {

struct TrackedArea {
  double x_min = -0.4, x_max = 0.4, y_min = -0.3, y_max = 0.3;  // m, world frame
  double margin = 0.08;  // m: closer than this to an edge, the robot is steered back
};

struct ExcitationParams {
  std::vector<double> levels = {0, 10000, 20000, 30000};  // PWM, on each motor
  int repeats = 20;                                       // times each pair is sent (usable steps)
  double step = 0.5;                                      // s each command is held
  std::uint64_t seed = 1;
  TrackedArea area;
  double return_pwm = 22000;   // PWM of both motors while steering back
  double return_gain = 12000;  // PWM per rad of heading error towards the centre
  // How the robot is steered back: "steer", the differential drive above (the
  // thesis robot: its left motor on the left); "seen", whichever pair's mean
  // step seen so far in this run brings it closest to the centre, facing it
  // (of the pairs that move it at least 1 mm: standing still never helps):
  // for a robot whose motors are placed anyhow (config/robots/).
  std::string return_mode = "steer";
  double return_facing = 0.1;  // m per rad: "seen" weighs the heading error after the step so
  int motors = 2;              // the robot description's: the grid is levels^motors commands
  // Instead of the grid: these commands (a design chosen elsewhere, e.g. by
  // scripts/active_design), each sent `repeats` times in a shuffled order.
  std::vector<MotorPwm> commands;
  // After the design: this many delay probes, each a still step (every motor
  // at 0) then a full-speed one (every motor at the top level), in that
  // order, not for the table: each gives fit_plant one still-to-moving and one
  // moving-to-still change more for the delays. step s of robot time each way.
  int delay_probes = 0;
};

void validate(const ExcitationParams& p);  // throws std::invalid_argument naming the field

struct ExcitationStep {
  std::uint32_t index = 0;
  MotorPwm pwm;
  bool usable = true;
  bool probe = false;  // a delay probe's step (never usable)
};

class ExcitationSchedule {
 public:
  explicit ExcitationSchedule(const ExcitationParams& params);

  // The step to send now, given the robot's latest pose. Call once per step.
  ExcitationStep next(const Pose2D& pose);
  bool done() const { return designDone() && probes_done_ >= params_.delay_probes; }

  // Commands in the grid: levels^motors (each motor at each level).
  std::size_t commands() const { return grid_.size(); }
  std::size_t usableSteps() const { return cursor_; }
  std::size_t totalUsableSteps() const { return order_.size(); }
  std::size_t returnSteps() const { return returns_; }
  std::size_t probeSteps() const { return probe_steps_; }
  // Usable steps sent so far per grid command: index i0 n^(m-1) + ... + i(m-1) for
  // motor k at level ik (two motors: left level i, right level j at i * n + j).
  const std::vector<int>& usableCounts() const { return counts_; }
  const MotorPwm& commandPwm(std::size_t command) const { return grid_.at(command); }
  const ExcitationParams& params() const { return params_; }
  // Seconds of robot time the whole schedule takes without returns.
  double plannedDuration() const {
    return static_cast<double>(order_.size() + 2 * params_.delay_probes) * params_.step;
  }

 private:
  bool designDone() const { return cursor_ >= order_.size(); }
  ExcitationStep probeStep(ExcitationStep s);
  MotorPwm steerToCentre(const Pose2D& pose) const;
  // return_mode "seen": the observed pair that brings the robot closest; none before any is seen.
  std::optional<MotorPwm> bestSeenToCentre(const Pose2D& pose) const;
  void recordStep(const Pose2D& pose);

  ExcitationParams params_;
  std::vector<MotorPwm> grid_;      // levelGrid(levels, motors)
  std::vector<std::size_t> order_;  // pair per usable step
  std::size_t cursor_ = 0;
  std::vector<int> counts_;
  std::size_t returns_ = 0;
  int probes_done_ = 0;          // delay probes whose full-speed step is sent
  std::size_t probe_steps_ = 0;  // their steps, still and full-speed
  bool probe_still_ = true;      // the next probe step is the still one
  std::uint32_t index_ = 0;
  bool returning_ = false;
  // The steps seen: per pair the sum of the robot-frame (dx, dy, dyaw) and their count.
  std::vector<Eigen::Vector3d> seen_sum_;
  std::vector<int> seen_n_;
  std::optional<Pose2D> last_pose_;
  long last_pair_ = -1;  // the pair of the last step sent (-1: a return or nothing)
};

}  // namespace collect
}  // namespace prismbot
