#include "prismbot/planner/motion_model.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace planner {
namespace {

unsigned pwmValue(const YamlField& f) { return static_cast<unsigned>(f.asInt(0, 65535)); }

// A cell's PWM: `pwm: [m0, m1, ...]`, one per motor, or (two-motor files
// written before the N-motor message) `left:` and `right:`.
MotorPwm cellPwm(const YamlField& c, int motors) {
  if (!c.has("pwm") && motors == 2 && c.has("left")) {
    return MotorPwm{pwmValue(c["left"]), pwmValue(c["right"])};
  }
  const YamlField f = c["pwm"];
  if (f.size() != static_cast<std::size_t>(motors)) {
    f.fail("has " + std::to_string(f.size()) + " values; the model's robot has " +
           std::to_string(motors) + " motors");
  }
  MotorPwm pwm = MotorPwm::zeros(motors);
  for (int i = 0; i < motors; ++i) pwm[i] = pwmValue(f.at(static_cast<std::size_t>(i)));
  return pwm;
}

std::unique_ptr<MotionModel> loadTable(const YamlField& root, double dt, const std::string& file,
                                       int motors) {
  const YamlField cells = root["cells"];
  if (cells.size() == 0) cells.fail("has no cells");
  std::vector<GaussianTableModel::Cell> out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const YamlField c = cells.at(i);
    GaussianTableModel::Cell cell;
    cell.pwm = cellPwm(c, motors);
    cell.n = c.has("n") ? static_cast<int>(c["n"].asInt(1, 1L << 30)) : 1;
    cell.step.mean = c["mean"].asVector3();
    cell.step.stddev = c["std"].asVector3();
    if ((cell.step.stddev.array() < 0).any()) c["std"].fail("spreads must not be negative");
    for (const auto& other : out) {
      if (other.pwm == cell.pwm) c.fail("a second cell for the same PWM " + cell.pwm.toString());
    }
    out.push_back(cell);
  }
  return std::make_unique<GaussianTableModel>(dt, file, out);
}

std::unique_ptr<MotionModel> loadMlp(const YamlField& root, double dt, const std::string& file,
                                     int motors) {
  const double input_scale = root["input_scale"].asDouble();
  if (!(input_scale > 0)) root["input_scale"].fail("must be positive");
  const YamlField layers = root["layers"];
  if (layers.size() == 0) layers.fail("has no layers");
  std::vector<MlpModel::Layer> out;
  long inputs = motors;  // one PWM per motor
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const YamlField l = layers.at(i);
    MlpModel::Layer layer;
    const std::string activation = l["activation"].asString();
    if (activation != "tanh" && activation != "linear") {
      l["activation"].fail("must be tanh or linear, got '" + activation + "'");
    }
    layer.tanh = activation == "tanh";
    const YamlField w = l["weights"];
    const std::size_t rows = w.size();
    if (rows == 0) w.fail("has no rows");
    layer.weights.resize(static_cast<long>(rows), inputs);
    for (std::size_t r = 0; r < rows; ++r) {
      const std::vector<double> row = w.at(r).asDoubles();
      if (static_cast<long>(row.size()) != inputs) {
        w.at(r).fail("has " + std::to_string(row.size()) + " weights; the layer's input has " +
                     std::to_string(inputs));
      }
      for (long c = 0; c < inputs; ++c) layer.weights(static_cast<long>(r), c) = row[c];
    }
    const std::vector<double> bias = l["bias"].asDoubles();
    if (bias.size() != rows) {
      l["bias"].fail("has " + std::to_string(bias.size()) + " values for " + std::to_string(rows) +
                     " units");
    }
    layer.bias = Eigen::Map<const Eigen::VectorXd>(bias.data(), static_cast<long>(bias.size()));
    inputs = static_cast<long>(rows);
    out.push_back(layer);
  }
  if (inputs != 3)
    layers.fail("the last layer must have 3 outputs (dx, dy, dyaw), has " + std::to_string(inputs));
  if (out.back().tanh)
    layers.at(out.size() - 1)["activation"].fail("the last layer must be linear");
  const Eigen::Vector3d residual = root["residual_std"].asVector3();
  if ((residual.array() < 0).any()) root["residual_std"].fail("spreads must not be negative");
  return std::make_unique<MlpModel>(dt, file, input_scale, out, residual);
}

double kernel(const GaussianProcessModel::Process& p, const Eigen::VectorXd& a,
              const Eigen::VectorXd& b) {
  return p.constant * std::exp(-0.5 * (a - b).cwiseQuotient(p.length_scales).squaredNorm());
}

// One process of a file: its hyperparameters and targets; the kernel matrix of
// the inputs and its factor are built here.
GaussianProcessModel::Process loadProcess(const YamlField& f, const Eigen::MatrixXd& inputs,
                                          bool keep_factor) {
  GaussianProcessModel::Process p;
  p.constant = f["constant"].asDouble(1e-12, 1e12);
  const std::vector<double> l = f["length_scales"].asDoubles();
  if (static_cast<long>(l.size()) != inputs.cols()) {
    f["length_scales"].fail("needs one per motor (" + std::to_string(inputs.cols()) + ")");
  }
  p.length_scales = Eigen::Map<const Eigen::VectorXd>(l.data(), static_cast<long>(l.size()));
  if ((p.length_scales.array() <= 0).any()) f["length_scales"].fail("must be positive");
  p.noise = f["noise"].asDouble(0.0, 1e12);
  p.offset = f["offset"].asDouble();
  p.scale = f["scale"].asDouble(1e-300, 1e300);
  const std::vector<double> t = f["targets"].asDoubles();
  if (static_cast<long>(t.size()) != inputs.rows()) {
    f["targets"].fail("needs one per input (" + std::to_string(inputs.rows()) + ")");
  }
  const long n = inputs.rows();
  Eigen::MatrixXd K(n, n);
  for (long i = 0; i < n; ++i) {
    for (long j = 0; j <= i; ++j) {
      K(i, j) = K(j, i) = kernel(p, inputs.row(i).transpose(), inputs.row(j).transpose());
    }
    K(i, i) += p.noise;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  if (llt.info() != Eigen::Success) f.fail("its kernel matrix is not positive definite");
  if (keep_factor) p.lower = llt.matrixL();
  Eigen::VectorXd z(n);
  for (long i = 0; i < n; ++i) z[i] = (t[static_cast<std::size_t>(i)] - p.offset) / p.scale;
  p.alpha = llt.solve(z);
  return p;
}

std::unique_ptr<MotionModel> loadGp(const YamlField& root, double dt, const std::string& file,
                                    int motors) {
  const double input_scale = root["input_scale"].asDouble();
  if (!(input_scale > 0)) root["input_scale"].fail("must be positive");
  const YamlField in = root["inputs"];
  if (in.size() < 2) in.fail("needs at least two training inputs");
  Eigen::MatrixXd inputs(static_cast<long>(in.size()), motors);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const std::vector<double> row = in.at(i).asDoubles();
    if (static_cast<int>(row.size()) != motors) {
      in.at(i).fail("has " + std::to_string(row.size()) + " values; the model's robot has " +
                    std::to_string(motors) + " motors");
    }
    for (int m = 0; m < motors; ++m) {
      inputs(static_cast<long>(i), m) = row[static_cast<std::size_t>(m)];
    }
  }
  const YamlField axes = root["axes"];
  if (axes.size() != 3) axes.fail("needs three axes (dx, dy, dyaw)");
  std::vector<GaussianProcessModel::Axis> out;
  for (std::size_t a = 0; a < 3; ++a) {
    GaussianProcessModel::Axis axis;
    axis.mean = loadProcess(axes.at(a)["mean"], inputs, true);
    axis.log_variance = loadProcess(axes.at(a)["log_variance"], inputs, false);
    out.push_back(std::move(axis));
  }
  return std::make_unique<GaussianProcessModel>(dt, file, input_scale, inputs, std::move(out));
}

// The kernel between x and every training input.
Eigen::VectorXd kernelVector(const GaussianProcessModel::Process& p, const Eigen::MatrixXd& inputs,
                             const Eigen::VectorXd& x) {
  Eigen::VectorXd k(inputs.rows());
  for (long i = 0; i < inputs.rows(); ++i) k[i] = kernel(p, x, inputs.row(i).transpose());
  return k;
}

double posteriorMean(const GaussianProcessModel::Process& p, const Eigen::VectorXd& k) {
  return p.offset + p.scale * k.dot(p.alpha);
}

// The variance of the posterior mean (a process loaded with its factor).
double posteriorVariance(const GaussianProcessModel::Process& p, const Eigen::VectorXd& k) {
  const Eigen::VectorXd v = p.lower.triangularView<Eigen::Lower>().solve(k);
  return p.scale * p.scale * std::max(p.constant - v.squaredNorm(), 0.0);
}

// A model's input: each motor's PWM times input_scale; throws std::out_of_range
// for a command of another motor count than the model takes.
Eigen::VectorXd scaledInput(const MotionModel& model, const MotorPwm& pwm, long motors,
                            double input_scale) {
  if (pwm.motors() != motors) {
    throw std::out_of_range(model.file() + ": the " + model.kind() + " model takes " +
                            std::to_string(motors) + " motors' PWM, not " +
                            std::to_string(pwm.motors()));
  }
  Eigen::VectorXd x(pwm.motors());
  for (int m = 0; m < pwm.motors(); ++m) x[m] = pwm[m] * input_scale;
  return x;
}

}  // namespace

GaussianProcessModel::GaussianProcessModel(double dt, std::string file, double input_scale,
                                           Eigen::MatrixXd inputs, std::vector<Axis> axes)
    : MotionModel(dt, std::move(file)),
      input_scale_(input_scale),
      inputs_(std::move(inputs)),
      axes_(std::move(axes)) {}

StepGaussian GaussianProcessModel::predict(const MotorPwm& pwm) const {
  const Eigen::VectorXd x = scaledInput(*this, pwm, inputs_.cols(), input_scale_);
  StepGaussian g;
  for (int a = 0; a < 3; ++a) {
    const Axis& axis = axes_[static_cast<std::size_t>(a)];
    const Eigen::VectorXd k_mean = kernelVector(axis.mean, inputs_, x);
    const double log_var =
        posteriorMean(axis.log_variance, kernelVector(axis.log_variance, inputs_, x));
    g.mean[a] = posteriorMean(axis.mean, k_mean);
    g.stddev[a] = std::sqrt(std::exp(log_var) + posteriorVariance(axis.mean, k_mean));
  }
  return g;
}

GaussianTableModel::GaussianTableModel(double dt, std::string file, std::vector<Cell> cells)
    : MotionModel(dt, std::move(file)), cells_(std::move(cells)) {}

StepGaussian GaussianTableModel::predict(const MotorPwm& pwm) const {
  for (const Cell& c : cells_) {
    if (c.pwm == pwm) return c.step;
  }
  throw std::out_of_range(this->file() + ": the table has no cell for PWM " + pwm.toString());
}

std::vector<MotorPwm> GaussianTableModel::measuredPairs() const {
  std::vector<MotorPwm> out;
  for (const Cell& c : cells_) out.push_back(c.pwm);
  return out;
}

MlpModel::MlpModel(double dt, std::string file, double input_scale, std::vector<Layer> layers,
                   const Eigen::Vector3d& residual_std)
    : MotionModel(dt, std::move(file)),
      input_scale_(input_scale),
      layers_(std::move(layers)),
      residual_std_(residual_std) {}

StepGaussian MlpModel::predict(const MotorPwm& pwm) const {
  Eigen::VectorXd x = scaledInput(*this, pwm, layers_.front().weights.cols(), input_scale_);
  for (const Layer& l : layers_) {
    x = l.weights * x + l.bias;
    if (l.tanh) x = x.array().tanh();
  }
  StepGaussian g;
  g.mean = x.head<3>();
  g.stddev = residual_std_;
  return g;
}

std::unique_ptr<MotionModel> loadMotionModel(const std::string& file, double expected_dt) {
  const YamlField root = YamlField::loadFile(file);
  const std::string format = root["format"].asString();
  if (format != "prismbot-model/1")
    root["format"].fail("must be prismbot-model/1, got '" + format + "'");
  const double dt = root["dt"].asDouble(1e-3, 60.0);
  if (expected_dt > 0 && std::abs(dt - expected_dt) > 1e-9) {
    std::ostringstream s;
    s << "is " << dt << " s but the controller steps every " << expected_dt << " s";
    root["dt"].fail(s.str());
  }
  const YamlField outputs = root["outputs"];
  if (outputs.size() != 3 || outputs.at(0).asString() != "dx" || outputs.at(1).asString() != "dy" ||
      outputs.at(2).asString() != "dyaw") {
    outputs.fail("must be [dx, dy, dyaw]");
  }
  RobotIdentity robot;
  if (root.has("robot")) {
    const YamlField r = root["robot"];
    robot.name = r["name"].asString();
    robot.motors = static_cast<int>(r["motors"].asInt(kMinMotors, kMaxMotors));
  }
  const std::string kind = root["kind"].asString();
  std::unique_ptr<MotionModel> model;
  if (kind == "gaussian_table") {
    model = loadTable(root, dt, file, robot.motors);
  } else if (kind == "mlp") {
    model = loadMlp(root, dt, file, robot.motors);
  } else if (kind == "gaussian_process") {
    model = loadGp(root, dt, file, robot.motors);
  } else {
    root["kind"].fail("must be gaussian_table, mlp or gaussian_process, got '" + kind + "'");
  }
  model->setRobot(robot);
  if (root.has("pwm_levels")) {
    const YamlField f = root["pwm_levels"];
    std::vector<double> levels;
    for (std::size_t i = 0; i < f.size(); ++i) levels.push_back(f.at(i).asDouble(0, 65535));
    model->setTrainedLevels(levels);
  }
  return model;
}

std::string motorCountMismatch(const MotionModel& model, int motors) {
  if (model.robot().motors == motors) return "";
  return model.file() + " is a model of a " + std::to_string(model.robot().motors) +
         "-motor robot; this robot has " + std::to_string(motors) + " motors";
}

std::string robotMismatch(const MotionModel& model, const std::string& robot) {
  const std::string& fitted = model.robot().name;
  if (fitted.empty() || fitted == robot) return "";
  return model.file() + " was fitted on robot '" + fitted + "', not on '" + robot +
         "': it predicts that robot's motion";
}

}  // namespace planner
}  // namespace prismbot
