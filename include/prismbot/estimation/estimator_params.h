// The estimator nodelet's parameters (prismbot/Estimator): the struct's
// initialisers are the defaults, the table names them for rosparam, and
// config/estimator.yaml documents them (checked against the table by a test).
#pragma once

#include <string>

#include "prismbot/common/param_table.h"
#include "prismbot/estimation/pose_estimator.h"

namespace prismbot {
namespace estimation {

struct EstimatorNodeletParams {
  std::string model_file;  // the learned model (prismbot-model/1): the command's step
  std::string robot_file;  // "": the thesis robot
  EstimatorConfig filter;
  bool use_gyro = true;       // the imu topic's yaw rate; false: the model's turn alone
  double publish_rate = 120;  // Hz of pose_estimate
  std::string world_frame = "world";
  double diagnostics_period = 1.0;  // s
};

const ParamTable& estimatorParamTable();

}  // namespace estimation
}  // namespace prismbot
