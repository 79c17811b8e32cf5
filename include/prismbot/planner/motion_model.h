// A learned motion model (a prismbot-model/1 file, written by fit_models): for
// a command (one PWM per motor), the Gaussian of the next control step's (dx, dy, dyaw) in the
// robot frame at the step's start, SI units. The table answers at its measured
// commands; the network at any, its spread taken from its held-out residuals.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "prismbot/common/motor_pwm.h"

namespace prismbot {
namespace planner {

struct StepGaussian {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();    // m, m, rad
  Eigen::Vector3d stddev = Eigen::Vector3d::Zero();  // m, m, rad
};

// Which robot a model was fitted on (its file's optional `robot:`; older files have none).
struct RobotIdentity {
  std::string name;  // the robot namespace of the bags' topics; "" unknown
  int motors = 2;
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  const RobotIdentity& robot() const { return robot_; }
  void setRobot(RobotIdentity robot) { robot_ = std::move(robot); }
  // Throws std::out_of_range for a pair the model cannot answer (a table's unmeasured pair).
  virtual StepGaussian predict(const MotorPwm& pwm) const = 0;
  // The pairs the model was fitted on (a table's cells; a network's are not recorded).
  virtual std::vector<MotorPwm> measuredPairs() const = 0;
  virtual bool answersAnyPair() const = 0;
  virtual std::string kind() const = 0;
  double dt() const { return dt_; }
  const std::string& file() const { return file_; }
  // The PWM levels of the grid the model was fitted on (the file's optional
  // `pwm_levels`; none for a scattered design): a network has seen only their
  // commands, so a planner without levels of its own plans over them.
  const std::vector<double>& trainedLevels() const { return trained_levels_; }
  void setTrainedLevels(std::vector<double> levels) { trained_levels_ = std::move(levels); }

 protected:
  MotionModel(double dt, std::string file) : dt_(dt), file_(std::move(file)) {}

 private:
  double dt_;
  std::string file_;
  RobotIdentity robot_;
  std::vector<double> trained_levels_;  // PWM
};

// "" when the model is for a robot of `motors` motors; else why it cannot drive
// this one (the controller refuses it).
std::string motorCountMismatch(const MotionModel& model, int motors);

// "" when the model may drive `robot` (a namespace's last part); else what is
// wrong: a model fitted on another robot, to warn about.
std::string robotMismatch(const MotionModel& model, const std::string& robot);

class GaussianTableModel : public MotionModel {
 public:
  struct Cell {
    MotorPwm pwm;
    int n = 0;
    StepGaussian step;
  };
  GaussianTableModel(double dt, std::string file, std::vector<Cell> cells);
  StepGaussian predict(const MotorPwm& pwm) const override;
  std::vector<MotorPwm> measuredPairs() const override;
  bool answersAnyPair() const override { return false; }
  std::string kind() const override { return "gaussian_table"; }

 private:
  std::vector<Cell> cells_;
};

class MlpModel : public MotionModel {
 public:
  struct Layer {
    Eigen::MatrixXd weights;  // rows: output units
    Eigen::VectorXd bias;
    bool tanh = true;  // false: linear
  };
  MlpModel(double dt, std::string file, double input_scale, std::vector<Layer> layers,
           const Eigen::Vector3d& residual_std);
  StepGaussian predict(const MotorPwm& pwm) const override;
  std::vector<MotorPwm> measuredPairs() const override { return {}; }
  bool answersAnyPair() const override { return true; }
  std::string kind() const override { return "mlp"; }

 private:
  double input_scale_;
  std::vector<Layer> layers_;  // the first's columns: one input per motor
  Eigen::Vector3d residual_std_;
};

// A Gaussian process per axis for the mean and one for the log of the step's
// variance (src/prismbot/fitting/gp_fit.py says how they are fitted): it answers any
// command, with a spread that depends on the command: sqrt(exp(log-variance)
// + the mean's posterior variance). The file holds the training inputs,
// targets and hyperparameters; the kernel matrices are built and factorised here.
class GaussianProcessModel : public MotionModel {
 public:
  struct Process {
    double constant = 1.0;  // c of c exp(-|(a - b) / l|^2 / 2)
    Eigen::VectorXd length_scales;
    double noise = 0.0;                // white noise on the diagonal
    double offset = 0.0, scale = 1.0;  // target = offset + scale * standardised
    Eigen::VectorXd alpha;             // K^-1 standardised targets
    Eigen::MatrixXd lower;             // K's Cholesky factor (the mean's: for its variance)
  };
  struct Axis {
    Process mean, log_variance;
  };
  GaussianProcessModel(double dt, std::string file, double input_scale, Eigen::MatrixXd inputs,
                       std::vector<Axis> axes);
  StepGaussian predict(const MotorPwm& pwm) const override;
  std::vector<MotorPwm> measuredPairs() const override { return {}; }
  bool answersAnyPair() const override { return true; }
  std::string kind() const override { return "gaussian_process"; }

 private:
  double input_scale_;
  Eigen::MatrixXd inputs_;  // training inputs, one row per step (scaled PWM)
  std::vector<Axis> axes_;
};

// Reads and validates a model file. Throws YamlError naming the file and the
// field: a wrong format, kind or dt, a missing field, a shape that does not
// fit, a non-finite number. expected_dt > 0 also checks the model's step.
std::unique_ptr<MotionModel> loadMotionModel(const std::string& file, double expected_dt = 0.0);

}  // namespace planner
}  // namespace prismbot
