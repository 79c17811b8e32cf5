// Calibrating the rig at the start of a session: a few seconds of known
// commands, and from the steps the robot makes under them, the rigid body's
// heading offset against the learned model's frame (what Motive's body x axis
// is turned from the frame the model was collected in), with its uncertainty.
// The session model (planner/session_model.h) does the estimating, without
// drift; its posterior width is then widened by what the residuals show: their
// scatter against the model's spreads and their correlation from step to step
// (consecutive steps share the robot's slow disturbance), so the stated
// uncertainty holds on a real robot, not only on independent noise.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "prismbot/common/motor_pwm.h"
#include "prismbot/planner/motion_model.h"

namespace prismbot {
namespace planner {

struct CalibrationDesign {
  int steps = 40;                    // held commands (of the model's dt each: 20 s at 0.5 s)
  double min_travel_fraction = 0.5;  // commands that travel at least this share of the fastest
};

// The commands to hold, one a step: the model's commands (a table's cells, a
// network's grid) that travel far enough, ordered by where they go and cycled.
std::vector<MotorPwm> calibrationCommands(const MotionModel& model,
                                          const CalibrationDesign& design);

struct CalibrationStep {
  MotorPwm command;
  Eigen::Vector3d step;  // m, m, rad: in the tracked body frame at the step's start
};

struct BodyCalibration {
  // rad: the tracked body's x axis less the model's x axis; the mocap listener
  // subtracts it from every yaw (config/mocap_bodies.yaml: yaw_offset).
  double yaw_offset = 0.0;
  double yaw_offset_sd = 0.0;                  // rad, one standard deviation
  double scale = 1.0, scale_sd = 0.0;          // speed against the model's
  double curvature = 0.0, curvature_sd = 0.0;  // rad/m, a steady turn bias
  // rad from the tracked body x axis: where the robot walks when it goes straight.
  double walking_direction = 0.0;
  int steps = 0, rejected = 0;
  double inflation = 1.0;   // what the residuals widened the posterior by
  double robot_time = 0.0;  // s
};

// From the steps observed under known commands. Throws std::invalid_argument
// when fewer than three steps remain or a command is not the model's.
BodyCalibration calibrateBody(const MotionModel& model, const std::vector<CalibrationStep>& steps);

// The calibration as YAML (one field a line, units in comments).
std::string toYaml(const BodyCalibration& c);

}  // namespace planner
}  // namespace prismbot
