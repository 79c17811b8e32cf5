// The plant is its observations: the file states the table as the thesis
// measured it (a collection, each pair held for one step in shuffled order,
// poses at the step's ends), and this solves the hidden steady response and
// injected noise per PWM pair that the simulator runs on, so that the same
// measurement of the simulated robot gives the stated table back, whatever
// latency, spin-up, lurch, battery or floor the plant has.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "prismbot/sim/plant_config.h"

namespace prismbot {
namespace sim {

// One pair's step as measured the thesis' way, in the robot frame at the start.
struct MeasuredCell {
  std::size_t cell = 0;            // the table's cell (MotionTable::cellPwm)
  std::vector<double> pwm;         // its command, one PWM per motor
  double left = 0.0, right = 0.0;  // pwm[0], pwm[1]: a two-motor table's pair
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d std = Eigen::Vector3d::Zero();
  int n = 0;
};

struct SolveOptions {
  int mean_repeats =
      60;  // steps per pair while solving the means (noise off: exact up to carry-over)
  int spread_repeats = 200;  // steps per pair while solving the spreads (noise on)
  int mean_iterations = 4;
  int spread_iterations = 3;
  // The check holds the solved plant to the criterion of a long collection
  // (100 steps per pair, the fidelity issue's), measured on spread_repeats fresh draws.
  int criterion_repeats = 100;
  std::uint64_t seed =
      0x736f6c7665ull;  // the same draws every iteration: a fixed point, not a random walk
};

// Collects `repeats` steps per command of the table's grid in shuffled order,
// each held for one table step, on the open floor, and measures each step
// from motion-capture frames at its ends, as bag_steps does with a bag.
std::vector<MeasuredCell> measureThesisWay(const PlantConfig& config, int repeats,
                                           std::uint64_t seed);

// Fills config.steady (hidden means and injected spreads) and config.solve.
// Cells whose motors are both below the firmware's min_pwm cannot move, so
// their means stay the observation's; what carry-over from the previous
// command leaves there is the observation's bound on latency and spin-down.
void solvePlant(PlantConfig& config, const SolveOptions& options = SolveOptions());

// A plant file with the named effects switched off, solved: what every
// program that runs the simulated robot loads.
PlantConfig loadSolvedPlant(const std::string& file, const std::vector<std::string>& disabled = {});

// The thesis-way criterion for a collection of n steps per pair: each mean
// within max(4 sigma/sqrt(n), 0.1 mm or 0.003 rad), each spread within
// 4 sigma/sqrt(2(n-1)).
Reproduction compareWithTable(const MotionTable& observed,
                              const std::vector<MeasuredCell>& measured, int n);

}  // namespace sim
}  // namespace prismbot
