// Everything that makes one simulated Prism bot: its measured motion table and
// the effects no table holds. Loaded from a plant YAML file (config/plant_*.yaml
// documents every field), so another robot is another file.
#pragma once

#include <string>
#include <vector>

#include "prismbot/sim/motion_table.h"

namespace prismbot {
namespace sim {

struct NoiseConfig {
  bool enabled = true;
  double tau = 0.5;    // s, correlation time of the velocity disturbance
  double scale = 1.0;  // multiplies the table's spread
};

struct SpinUpConfig {
  bool enabled = true;
  double tau = 0.04;       // s, first-order lag of an eccentric-mass motor speeding up
  double tau_down = 0.04;  // s, slowing down (it coasts: nothing brakes it)
};

struct LatencyConfig {
  bool enabled = true;
  double command = 0.015;  // s, host to motors (radio, firmware)
  double mocap = 0.010;    // s, exposure to pose on the host
};

struct BatteryConfig {
  bool enabled = true;
  double capacity = 1200.0;      // s of running at full duty on one charge
  double initial_used = 0.3;     // fraction of the charge already used at start
  double end_pwm_factor = 0.8;   // effective PWM factor of an empty battery
  double full_duty_pwm = 30000;  // PWM counted as full duty for the drain
  // What pm.vbat reads (V): full to empty as the charge is used, less the
  // sag under load (at full duty). A one-cell LiPo's; none is measured here.
  double voltage_full = 4.2;
  double voltage_empty = 3.4;
  double voltage_sag = 0.15;
};

// The Crazyflie's IMU as the firmware logs it (gyro.* deg/s, acc.* g), on a
// vibrating robot: the body's motion, plus the eccentric masses' shaking
// (growing with the motors' speed squared: their centripetal force), plus
// the sensor's own noise and bias, sampled at `rate` and saturated at its
// range. The sizes are assumptions (no IMU log of a Prism bot exists): the
// plant family draws them over wide ranges.
struct ImuConfig {
  bool enabled = true;
  double rate = 100.0;          // Hz: the log block's rate
  double gyro_noise = 0.3;      // deg/s, per sample, motors still
  double gyro_bias = 0.5;       // deg/s on z, constant through a run
  double gyro_vibration = 8.0;  // deg/s per axis at full duty
  double gyro_range = 2000.0;   // deg/s
  double acc_noise = 0.004;     // g, per sample, motors still
  double acc_vibration = 0.6;   // g per axis at full duty
  double acc_range = 16.0;      // g
};

struct FloorConfig {
  bool enabled = true;
  double amplitude = 0.15;   // relative spread of the grip over the floor
  double wavelength = 0.12;  // m
  double turn_bias = 0.5;    // 1/m, spread of the curvature uneven grip adds to the path
  int waves = 6;
  unsigned seed = 7;  // the floor is a place: the same for every run by default
};

struct LurchConfig {
  bool enabled = true;
  double period = 0.3;   // s
  double depth = 0.6;    // 0: steady motion, 1: all of it in the lurch
  double sharpness = 4;  // exponent of the raised-cosine pulse
};

struct MocapConfig {
  double rate = 120.0;                  // Hz
  double position_noise = 2e-5;         // m, frame-to-frame jitter per axis
  double yaw_noise = 1e-3;              // rad, frame-to-frame jitter
  double calibration_error = 5e-4;      // m, spread of the smooth error over the volume
  double calibration_wavelength = 0.4;  // m
  double drop_probability = 0.0;        // chance a frame is lost
};

// Per-side strength of the drive (a replaced or damaged leg): each motor's
// PWM is scaled before the table is read.
struct LegsConfig {
  double left_gain = 1.0;  // a two-motor robot's
  double right_gain = 1.0;
  std::vector<double> gains;  // a robot of more motors: one per motor; empty: all 1
  double gain(int motor, int motors) const {
    if (motors == 2) return motor == 0 ? left_gain : right_gain;
    return gains.empty() ? 1.0 : gains[static_cast<std::size_t>(motor)];
  }
};

struct FirmwareConfig {
  double min_pwm = 1000;       // below this the firmware sends 0
  double max_pwm = 60000;      // firmware cap
  double watchdog_stop = 2.0;  // s without a setpoint before the firmware stops the motors
};

// What changed between the collection session, in which the table was
// measured, and the session the plant now runs in. The solver solves with
// these at zero (the table was measured without them); a collection run with
// them set is a later session's collection and shows them.
struct SessionConfig {
  // rad: Motive's rigid-body x axis less the robot's forward direction. A user
  // defines the rigid body by hand from the markers; redefined (or a marker
  // re-glued) between sessions, the reported heading is off by this.
  double yaw_offset = 0.0;
  double grip = 1.0;  // motion scale against the collection's floor (another surface, worn legs)
  // rad/m: a steady curvature added to the robot's walk (one leg worn, a
  // floor that slopes across the rig), unlike the floor's turn bias, which
  // changes from place to place and averages out.
  double turn_bias = 0.0;
};

// How far a measurement is from the observed table: the largest difference of a
// mean and of a spread over every pair and axis, each divided by what the
// thesis-way criterion allows it (1 = at the limit).
struct Reproduction {
  double worst_mean = 0.0;
  double worst_spread = 0.0;
  bool holds() const { return worst_mean <= 1.0 && worst_spread <= 1.0; }
};

// Set by solvePlant: how well the solved plant, measured the thesis' way on
// fresh draws, gives the observed table back, held to the criterion of a
// collection of `repeats` steps per pair.
struct SolveSummary : Reproduction {
  bool solved = false;
  int repeats = 0;
};

struct PlantConfig {
  std::string name = "prismbot";
  // The observation: one step per PWM pair as measured by collection + fit.
  MotionTable table;
  // Hidden: what the simulator runs on (steady response, injected noise),
  // solved from the observation by solvePlant(). Unsolved, the plant runs on
  // the observation itself with the noise's analytic correction.
  MotionTable steady;
  SolveSummary solve;
  SessionConfig session;
  double physics_dt = 0.001;  // s
  NoiseConfig noise;
  SpinUpConfig spin_up;
  LatencyConfig latency;
  BatteryConfig battery;
  LegsConfig legs;
  FloorConfig floor;
  LurchConfig lurch;
  MocapConfig mocap;
  FirmwareConfig firmware;
  ImuConfig imu;
};

// Throws YamlError naming the file and field when anything is missing or out of range.
PlantConfig loadPlantConfig(const std::string& file);

// Switches one realism effect off by name (noise, spin_up, latency, battery,
// floor, lurch), or every one of them ("all": the plant is then its table's
// means); throws std::invalid_argument naming the effects on a bad name.
// Leaves the plant unsolved: call solvePlant() again before running it.
void disableEffect(PlantConfig& config, const std::string& effect);
const char* const* effectNames();  // null-terminated

}  // namespace sim
}  // namespace prismbot
