// The whole simulated bench: the plant, the radio's command latency, and a
// motion-capture system that samples the true pose at its rate, adds its noise,
// drops frames and delivers each pose after its latency, stamped with the time
// it was measured. The sim nodelet and the batch evaluator both drive this.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/common/pose2d.h"
#include "prismbot/sim/prism_plant.h"
#include "prismbot/sim/robot_senses.h"

namespace prismbot {
namespace sim {

struct MocapSample {
  double stamp = 0.0;  // s, when the frame was exposed
  Pose2D pose;
};

class SimRig {
 public:
  SimRig(const PlantConfig& config, std::uint64_t seed, const Pose2D& start);

  // A command the host sent at time t (s); it reaches the motors after the latency.
  void sendCommand(double t, const MotorPwm& pwm);
  // Advances one physics step; returns the mocap frames that arrive at the host
  // during it, oldest first.
  std::vector<MocapSample> step();
  // Another robot pushed this one by (dx, dy) m (sim/contacts.h, pushApart).
  void displace(double dx, double dy) { plant_.displace(dx, dy); }
  // Stops or resumes the mocap stream (the robot keeps moving), e.g. an occlusion.
  void setTracking(bool tracked) { tracked_ = tracked; }

  double time() const { return plant_.time(); }
  // The motion capture's smooth position error at (x, y), m: its calibration.
  Eigen::Vector2d calibrationError(double x, double y) const;
  double physicsDt() const { return plant_.config().physics_dt; }
  const PrismPlant& plant() const { return plant_; }
  // The robot's own senses (its IMU and battery voltage), off unless asked
  // for (a batch run has no use for them): the IMU samples since the last call.
  void enableSenses(bool on) { senses_on_ = on; }
  std::vector<ImuSample> takeImu();
  double batteryVoltage() const;

 private:
  struct PendingCommand {
    double apply_at;
    MotorPwm pwm;
  };
  PrismPlant plant_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::deque<PendingCommand> commands_;
  Eigen::Matrix<double, 8, 4> calibration_waves_;  // kx, ky, phase x, phase y
  std::deque<MocapSample> in_flight_;
  double last_setpoint_ = 0.0;  // when the firmware last got a setpoint
  double next_frame_ = 0.0;
  long frame_index_ = 0;
  bool tracked_ = true;
  RobotSenses senses_;  // its own random stream: the plant's and the mocap's are untouched
  bool senses_on_ = false;
  std::vector<ImuSample> imu_;
};

}  // namespace sim
}  // namespace prismbot
