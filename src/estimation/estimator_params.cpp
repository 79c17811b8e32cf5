#include "prismbot/estimation/estimator_params.h"

namespace prismbot {
namespace estimation {

const ParamTable& estimatorParamTable() {
  static const EstimatorNodeletParams d;
  static const EstimatorConfig& f = d.filter;
  static const ParamTable table("prismbot/Estimator",
                                {
                                    {"model_file", d.model_file},
                                    {"robot_file", d.robot_file},
                                    {"use_gyro", d.use_gyro},
                                    {"publish_rate", d.publish_rate, 1, 1000},
                                    {"world_frame", d.world_frame},
                                    {"diagnostics_period", d.diagnostics_period, 0.1, 60},
                                    {"pose_sd", f.pose_sd, 1e-7, 0.1},
                                    {"yaw_sd", f.yaw_sd, 1e-6, 1.0},
                                    {"yaw_rate_sd", f.yaw_rate_sd, 1e-6, 10.0},
                                    {"yaw_rate_timeout", f.yaw_rate_timeout, 1e-3, 1.0},
                                    {"motion_spread_scale", f.motion_spread_scale, 1e-3, 100.0},
                                    {"history", f.history, 0.01, 5.0},
                                    {"gate", f.gate, 1.0, 1e6},
                                    {"reset_after", f.reset_after, 1, 1000},
                                });
  return table;
}

}  // namespace estimation
}  // namespace prismbot
