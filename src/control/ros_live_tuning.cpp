#include "prismbot/control/ros_live_tuning.h"

#include <stdexcept>

namespace prismbot {
namespace control {

LiveTuning::LiveTuning(const ros::NodeHandle& pnh, std::mutex& controller_mutex,
                       DiffDriveStrategy* diff_drive, MdpStrategy* mdp)
    : controller_mutex_(controller_mutex), diff_drive_(diff_drive), mdp_(mdp) {
  if (diff_drive_) {
    const DiffDriveParams& p = diff_drive_->params();
    diff_drive_server_ = std::make_unique<dynamic_reconfigure::Server<prismbot::DiffDriveConfig>>(
        diff_drive_lock_, ros::NodeHandle(pnh, "diff_drive"));
    prismbot::DiffDriveConfig c;
    c.pwm_nominal = p.pwm_nominal, c.gain = p.gain, c.scale_factor = p.scale_factor;
    c.pwm_min = p.pwm_min, c.pwm_max = p.pwm_max;
    diff_drive_server_->updateConfig(c);  // what runs, before any callback
    diff_drive_server_->setCallback(
        [this](prismbot::DiffDriveConfig& config, uint32_t level) { onDiffDrive(config, level); });
  }
  if (mdp_) {
    const MdpCostWeights w = mdp_->costWeights();
    mdp_server_ = std::make_unique<dynamic_reconfigure::Server<prismbot::MdpConfig>>(
        mdp_lock_, ros::NodeHandle(pnh, "mdp"));
    prismbot::MdpConfig c;
    c.w1 = w.w1, c.w1_squared = w.w1_squared, c.w_heading = w.w_heading, c.w2 = w.w2;
    mdp_server_->updateConfig(c);
    mdp_server_->setCallback(
        [this](prismbot::MdpConfig& config, uint32_t level) { onMdp(config, level); });
  }
}

void LiveTuning::onDiffDrive(prismbot::DiffDriveConfig& config, uint32_t) {
  std::lock_guard<std::mutex> lock(controller_mutex_);
  DiffDriveParams p = diff_drive_->params();
  const DiffDriveParams before = p;
  p.pwm_nominal = config.pwm_nominal, p.gain = config.gain, p.scale_factor = config.scale_factor;
  p.pwm_min = config.pwm_min, p.pwm_max = config.pwm_max;
  try {
    diff_drive_->setParams(p);
    if (p.gain != before.gain || p.scale_factor != before.scale_factor ||
        p.pwm_nominal != before.pwm_nominal || p.pwm_min != before.pwm_min ||
        p.pwm_max != before.pwm_max) {
      ROS_INFO_STREAM("diff_drive retuned: pwm_nominal "
                      << p.pwm_nominal << ", gain " << p.gain << ", scale_factor " << p.scale_factor
                      << ", pwm " << p.pwm_min << ".." << p.pwm_max);
    }
  } catch (const std::invalid_argument& e) {
    ROS_ERROR_STREAM("diff_drive retune refused, the running gains kept: " << e.what());
    config.pwm_nominal = before.pwm_nominal, config.gain = before.gain;
    config.scale_factor = before.scale_factor, config.pwm_min = before.pwm_min;
    config.pwm_max = before.pwm_max;
  }
}

void LiveTuning::onMdp(prismbot::MdpConfig& config, uint32_t) {
  const MdpCostWeights before = mdp_->costWeights();
  const MdpCostWeights w{config.w1, config.w1_squared, config.w_heading, config.w2};
  try {
    mdp_->setCostWeights(w);
    if (w.w1 != before.w1 || w.w1_squared != before.w1_squared || w.w_heading != before.w_heading ||
        w.w2 != before.w2) {
      ROS_INFO_STREAM("mdp cost weights retuned: w1 " << w.w1 << ", w1_squared " << w.w1_squared
                                                      << ", w_heading " << w.w_heading << ", w2 "
                                                      << w.w2 << " (from the next solve)");
    }
  } catch (const std::invalid_argument& e) {
    ROS_ERROR_STREAM("mdp retune refused, the running weights kept: " << e.what());
    config.w1 = before.w1, config.w1_squared = before.w1_squared;
    config.w_heading = before.w_heading, config.w2 = before.w2;
  }
}

}  // namespace control
}  // namespace prismbot
