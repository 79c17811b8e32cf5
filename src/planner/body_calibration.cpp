#include "prismbot/planner/body_calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "prismbot/common/travel_direction.h"
#include "prismbot/planner/session_model.h"

namespace prismbot {
namespace planner {
namespace {

// The commands a model answers: a table's cells, or a network's grid.
std::vector<MotorPwm> modelCommands(const MotionModel& model) {
  std::vector<MotorPwm> commands = model.measuredPairs();
  if (commands.empty() && !model.trainedLevels().empty())
    commands = levelGrid(model.trainedLevels(), model.robot().motors);
  if (commands.empty()) {
    throw std::invalid_argument(model.file() +
                                ": records neither measured commands nor the levels it was "
                                "fitted on (pwm_levels); no calibration commands to choose");
  }
  return commands;
}

}  // namespace

std::vector<MotorPwm> calibrationCommands(const MotionModel& model,
                                          const CalibrationDesign& design) {
  if (design.steps < 3) throw std::invalid_argument("calibration: steps must be at least 3");
  struct Candidate {
    MotorPwm command;
    double heading;  // rad, where its step goes
    double travel;   // m per step
  };
  std::vector<Candidate> all;
  double fastest = 0.0;
  for (const MotorPwm& c : modelCommands(model)) {
    const StepGaussian s = model.predict(c);
    fastest = std::max(fastest, s.mean.head<2>().norm());  // m per step
    all.push_back({c, std::atan2(s.mean.y(), s.mean.x()), s.mean.head<2>().norm()});
  }
  std::vector<Candidate> kept;
  for (const Candidate& c : all) {
    if (c.travel >= design.min_travel_fraction * fastest) kept.push_back(c);
  }
  if (kept.empty() || fastest <= 0) {
    throw std::invalid_argument(model.file() + ": no command is predicted to move the robot");
  }
  std::sort(kept.begin(), kept.end(),
            [](const Candidate& a, const Candidate& b) { return a.heading < b.heading; });
  std::vector<MotorPwm> out;
  for (int i = 0; i < design.steps; ++i)
    out.push_back(kept[static_cast<std::size_t>(i) % kept.size()].command);
  return out;
}

BodyCalibration calibrateBody(const MotionModel& model, const std::vector<CalibrationStep>& steps) {
  SessionModelParams p;
  p.enabled = true;
  p.drift_rotation = p.drift_scale = p.drift_curvature = 0.0;  // one session, seconds long
  p.noise_inflation = 1.0;  // the residuals below say how much wider it is
  SessionModel session(p);
  std::vector<StepGaussian> predicted;
  std::vector<const CalibrationStep*> used;
  for (const CalibrationStep& s : steps) {
    const StepGaussian g = model.predict(s.command);  // throws for a command it cannot answer
    if (session.observe(g.mean, g.stddev.cwiseProduct(g.stddev), s.step)) {
      predicted.push_back(g);
      used.push_back(&s);
    }
  }
  if (used.size() < 3) {
    throw std::invalid_argument("calibration: " + std::to_string(used.size()) + " of " +
                                std::to_string(steps.size()) +
                                " steps fit the model; at least 3 are needed");
  }
  // The residuals against the fit, in units of the model's spread: their
  // scatter and their lag-one correlation (per translation axis, pooled).
  std::vector<Eigen::Vector2d> r;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const Eigen::Vector3d mean = session.apply(predicted[i]).mean;
    const Eigen::Vector2d sd = predicted[i].stddev.head<2>().cwiseMax(p.noise_floor_xy);
    r.push_back((used[i]->step.head<2>() - mean.head<2>()).cwiseQuotient(sd));
  }
  double sq = 0.0, lag = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    sq += r[i].squaredNorm();
    if (i > 0) lag += r[i].dot(r[i - 1]);
  }
  const double n = static_cast<double>(r.size());
  const double scatter = sq / (2.0 * n);
  const double rho = std::clamp(sq > 0 ? (lag / (2.0 * (n - 1))) / scatter : 0.0, 0.0, 0.9);

  BodyCalibration c;
  c.inflation = std::sqrt(std::max(1.0, scatter) * (1.0 + rho) / (1.0 - rho));
  c.yaw_offset = -session.rotation();
  c.yaw_offset_sd = session.rotationSd() * c.inflation;
  c.scale = session.scale();
  c.scale_sd = session.scaleSd() * c.inflation;
  c.curvature = session.curvature();
  c.curvature_sd = session.curvatureSd() * c.inflation;
  std::vector<Eigen::Vector3d> means;
  for (const MotorPwm& m : modelCommands(model)) means.push_back(model.predict(m).mean);
  c.walking_direction = wrapAngle(travelDirection(means) + session.rotation());
  c.steps = static_cast<int>(used.size());
  c.rejected = static_cast<int>(steps.size() - used.size());
  c.robot_time = static_cast<double>(steps.size()) * model.dt();
  return c;
}

std::string toYaml(const BodyCalibration& c) {
  std::ostringstream o;
  o.precision(6);
  o << "yaw_offset: " << c.yaw_offset << "  # rad: the tracked body's x axis less the model's\n"
    << "yaw_offset_sd: " << c.yaw_offset_sd << "  # rad, one standard deviation\n"
    << "walking_direction: " << c.walking_direction
    << "  # rad from the tracked body's x axis, before the offset is applied\n"
    << "scale: " << c.scale << "  # speed against the model's\n"
    << "scale_sd: " << c.scale_sd << "\n"
    << "curvature: " << c.curvature << "  # rad/m, a steady turn bias\n"
    << "curvature_sd: " << c.curvature_sd << "\n"
    << "steps: " << c.steps << "  # used\n"
    << "rejected: " << c.rejected << "  # steps the gate left out\n"
    << "inflation: " << c.inflation << "  # the residuals' widening of the posterior\n"
    << "robot_time: " << c.robot_time << "  # s\n";
  return o.str();
}

}  // namespace planner
}  // namespace prismbot
