// The strategies' parameters, read one way from any source: a YAML section
// (the evaluator's parameter file) or rosparam (the nodelet). A Source answers
//   double getDouble(key, fallback, min, max), int getInt(key, fallback, min, max),
//   std::string getString(key, fallback), std::vector<double> getDoubles(key, fallback, min, max)
// and reports a value out of range under the key's full name; absent keys keep
// their defaults.
#pragma once

#include "prismbot/control/diff_drive.h"
#include "prismbot/control/mdp_strategy.h"

namespace prismbot {
namespace control {

template <class Source>
void readDiffDriveParams(const Source& s, DiffDriveParams& p) {
  p.pwm_nominal = s.getDouble("pwm_nominal", p.pwm_nominal, 0, 65535);
  p.gain = s.getDouble("gain", p.gain, 0, 1e7);
  p.scale_factor = s.getDouble("scale_factor", p.scale_factor, 0, 1e5);
  p.pwm_min = s.getDouble("pwm_min", p.pwm_min, 0, 65535);
  p.pwm_max = s.getDouble("pwm_max", p.pwm_max, 0, 65535);
  p.steer_sign = s.getDouble("steer_sign", p.steer_sign, -1, 1);
  p.left_motor = s.getInt("left_motor", p.left_motor, 0, kMaxMotors - 1);
  p.right_motor = s.getInt("right_motor", p.right_motor, 0, kMaxMotors - 1);
}

template <class Source>
void readMdpParams(const Source& s, MdpParams& p) {
  p.model_file = s.getString("model_file", p.model_file);
  p.step = s.getDouble("step", p.step, 1e-3, 10);
  p.solver = s.getString("solver", p.solver);
  p.decision = s.getString("decision", p.decision);
  p.w1 = s.getDouble("w1", p.w1, 0, 1e9);
  p.w1_squared = s.getDouble("w1_squared", p.w1_squared, 0, 1e12);
  p.w2 = s.getDouble("w2", p.w2, 0, 1e9);
  p.w_heading = s.getDouble("w_heading", p.w_heading, 0, 1e9);
  p.bias_tau = s.getDouble("bias_tau", p.bias_tau, 0, 1e4);
  p.bias_limit = s.getDouble("bias_limit", p.bias_limit, 0, 0.1);
  p.w_progress = s.getDouble("w_progress", p.w_progress, 0, 1e9);
  p.w_terminal = s.getDouble("w_terminal", p.w_terminal, 0, 1e9);
  p.discount = s.getDouble("discount", p.discount, 1e-6, 1);
  p.horizon = s.getInt("horizon", p.horizon, 1, 100);
  p.grid.nx = s.getInt("nx", p.grid.nx, 3, 1001);
  p.grid.ny = s.getInt("ny", p.grid.ny, 3, 1001);
  p.grid.nh = s.getInt("nh", p.grid.nh, 4, 720);
  p.grid.cell = s.getDouble("cell", p.grid.cell, 1e-4, 1.0);
  p.lookahead = s.getDouble("lookahead", p.lookahead, 0, 1);
  p.replan_period = s.getDouble("replan_period", p.replan_period, 0, 10);
  p.replan_cells = s.getDouble("replan_cells", p.replan_cells, 0.1, 8);
  p.replan_ahead = s.getDouble("replan_ahead", p.replan_ahead, 1e-3, 1);
  p.heading_from = s.getString("heading_from", p.heading_from);
  p.levels = s.getDoubles("levels", p.levels, 0, 65535);
  p.between_levels = s.getDoubles("between_levels", p.between_levels, 0, 65535);
  p.action_count = s.getInt("action_count", p.action_count, 0, 100000);
  p.min_travel = s.getDouble("min_travel", p.min_travel, 0, 1);
  p.coarse.from = s.getInt("coarse_from", p.coarse.from, 0, 99);
  p.coarse.cell_factor = s.getInt("coarse_cell_factor", p.coarse.cell_factor, 1, 8);
  p.coarse.heading_factor = s.getInt("coarse_heading_factor", p.coarse.heading_factor, 1, 8);
  planner::OnlineLearningParams& l = p.learn;
  l.enabled = s.getBool("learn_online", l.enabled);
  l.memory = s.getDouble("learn_memory", l.memory, 1, 1e6);
  l.prior_weight = s.getDouble("learn_prior_weight", l.prior_weight, 1e-6, 1e6);
  l.gate = s.getDouble("learn_gate", l.gate, 1e-3, 1e3);
  l.max_shift_xy = s.getDouble("learn_max_shift_xy", l.max_shift_xy, 0, 1);
  l.max_shift_yaw = s.getDouble("learn_max_shift_yaw", l.max_shift_yaw, 0, 3.2);
  l.rebuild_every = s.getInt("learn_rebuild_every", l.rebuild_every, 1, 100000);
  planner::SessionModelParams& m = p.session;
  m.enabled = s.getBool("session_model", m.enabled);
  m.prior_rotation_sd = s.getDouble("session_prior_rotation_sd", m.prior_rotation_sd, 1e-6, M_PI);
  m.prior_scale_sd = s.getDouble("session_prior_scale_sd", m.prior_scale_sd, 1e-6, 1);
  m.prior_curvature_sd = s.getDouble("session_prior_curvature_sd", m.prior_curvature_sd, 1e-6, 100);
  m.drift_rotation = s.getDouble("session_drift_rotation", m.drift_rotation, 0, 1);
  m.drift_scale = s.getDouble("session_drift_scale", m.drift_scale, 0, 1);
  m.drift_curvature = s.getDouble("session_drift_curvature", m.drift_curvature, 0, 10);
  m.noise_inflation = s.getDouble("session_noise_inflation", m.noise_inflation, 1, 100);
  m.noise_floor_xy = s.getDouble("session_noise_floor_xy", m.noise_floor_xy, 1e-6, 0.999);
  m.noise_floor_yaw = s.getDouble("session_noise_floor_yaw", m.noise_floor_yaw, 1e-6, 0.999);
  m.gate = s.getDouble("session_gate", m.gate, 1e-3, 1e3);
  m.plan_with_uncertainty = s.getBool("session_plan_with_uncertainty", m.plan_with_uncertainty);
  m.window = s.getDouble("session_window", m.window, 1e-3, 60);
  m.rebuild_tolerance = s.getDouble("session_rebuild_tolerance", m.rebuild_tolerance, 0, 10);
}

}  // namespace control
}  // namespace prismbot
