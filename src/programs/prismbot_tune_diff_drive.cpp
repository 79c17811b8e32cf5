// prismbot_tune_diff_drive: the baseline tuned as carefully as a learned
// controller will be. A grid search over nominal PWM, gain and scale factor on
// tuning seeds (101.. by default, never the evaluation's 1..10); prints the best
// gains for each nominal PWM (the error-speed front) and writes the most accurate
// of those that reach --min-speed (default 20 mm/s, half the robot's top speed:
// slower is always more accurate, so accuracy alone would pick a crawl).
#include <fstream>
#include <iostream>
#include <limits>

#include "prismbot/eval/batch.h"
#include "prismbot/eval/eval_options.h"

namespace {

const char* const kUsage =
    "usage: prismbot_tune_diff_drive [options] [--write FILE]\n"
    "Grid search of the differential-drive gains on the simulated robot; takes the\n"
    "options of prismbot_eval (seeds default to 10 tuning seeds from 101), and\n"
    "  --min-speed V   m/s the chosen gains must reach on average [0.02]\n";

struct Candidate {
  prismbot::control::DiffDriveParams params;
  prismbot::eval::BatchSummary summary;
};

// config/... for the package's own files, so the written file does not name this checkout.
std::string shortName(const std::string& file) {
  const std::string dir = prismbot::eval::defaultConfigDir() + "/";
  return file.rfind(dir, 0) == 0 ? "config/" + file.substr(dir.size()) : file;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  try {
    const eval::EvalOptions o = eval::parseEvalOptions(argc, argv, kUsage, true);
    const control::Path path = eval::loadPath(o);
    eval::EpisodeSpec spec = eval::makeSpec(o);
    const std::vector<std::uint64_t> seeds = eval::seedList(o);

    const std::vector<double> nominals = {16000, 18000, 20000, 22000, 24000, 26000, 28000, 30000};
    // Per nominal PWM: a wide coarse grid (log-spaced), then a finer one around its best.
    const std::vector<double> coarse_gains = {5000, 10000, 20000, 40000, 80000, 160000};
    const std::vector<double> coarse_scales = {15, 25, 40, 60, 90, 135};
    const std::vector<double> refine = {0.7, 0.85, 1.0, 1.2, 1.4};
    std::vector<Candidate> front;
    Candidate best;
    best.summary.mean_rms_cross_track = std::numeric_limits<double>::infinity();
    std::cout
        << "nominal  gain  scale  rms_cte_mm  rms_heading_rad  speed_mm_s  (best per nominal)\n";
    for (double nominal : nominals) {
      Candidate local;
      local.summary.mean_rms_cross_track = std::numeric_limits<double>::infinity();
      auto search = [&](const std::vector<double>& gains, const std::vector<double>& scales) {
        for (double gain : gains) {
          for (double scale : scales) {
            spec.strategy.diff_drive.pwm_nominal = nominal;
            spec.strategy.diff_drive.gain = gain;
            spec.strategy.diff_drive.scale_factor = scale;
            const eval::BatchSummary s = eval::runBatch(spec, path, seeds, "diff_drive");
            if (s.completed == static_cast<int>(seeds.size()) &&
                s.mean_rms_cross_track < local.summary.mean_rms_cross_track) {
              local = Candidate{spec.strategy.diff_drive, s};
            }
          }
        }
      };
      search(coarse_gains, coarse_scales);
      if (std::isfinite(local.summary.mean_rms_cross_track)) {
        std::vector<double> gains, scales;
        for (double f : refine) {
          gains.push_back(std::round(local.params.gain * f));
          scales.push_back(local.params.scale_factor * f);
        }
        search(gains, scales);
      }
      if (!std::isfinite(local.summary.mean_rms_cross_track)) {
        std::cout << nominal << "  (no gains complete the path)\n";
        continue;
      }
      std::cout << nominal << "  " << local.params.gain << "  " << local.params.scale_factor << "  "
                << local.summary.mean_rms_cross_track * 1e3 << "  "
                << local.summary.mean_rms_heading << "  " << local.summary.mean_speed * 1e3 << "\n";
      front.push_back(local);
      if (local.summary.mean_speed >= o.min_speed &&
          local.summary.mean_rms_cross_track < best.summary.mean_rms_cross_track) {
        best = local;
      }
    }
    if (!std::isfinite(best.summary.mean_rms_cross_track)) {
      throw std::runtime_error("no gains completed the path on every seed at the minimum speed");
    }
    std::cout << "best: pwm_nominal " << best.params.pwm_nominal << ", gain " << best.params.gain
              << ", scale_factor " << best.params.scale_factor << ": "
              << best.summary.mean_rms_cross_track * 1e3 << " mm RMS at "
              << best.summary.mean_speed * 1e3 << " mm/s\n";
    if (!o.write_file.empty()) {
      std::ofstream out(o.write_file);
      out << "# Differential-drive baseline (thesis Algorithm 1), tuned by\n"
          << "#   prismbot_tune_diff_drive --write " << o.write_file << "\n"
          << "# on plant " << shortName(o.plant_file) << ", " << seeds.size()
          << " tuning seeds from " << o.first_seed
          << ", grid of nominal PWM x gain x scale factor;\n"
          << "# the lowest mean RMS cross-track error that completes every run at a mean\n"
          << "# speed of at least " << o.min_speed * 1e3 << " mm/s.\n"
          << "# steering error e = -scale_factor * cross_track - heading_error (rad, + = left)\n"
          << "# left = pwm_nominal - gain * e, right = pwm_nominal + gain * e, clamped.\n"
          << "diff_drive:\n"
          << "  pwm_nominal: " << best.params.pwm_nominal << "  # PWM of both motors on the path\n"
          << "  gain: " << best.params.gain << "  # PWM per rad of steering error\n"
          << "  scale_factor: " << best.params.scale_factor
          << "  # rad of steering per m of cross-track error\n"
          << "  pwm_min: " << best.params.pwm_min << "  # clamp, PWM\n"
          << "  pwm_max: " << best.params.pwm_max
          << "  # clamp, PWM (the learned range ends at 30000)\n"
          << "  steer_sign: " << best.params.steer_sign
          << "  # 1: Algorithm 1; -1: the motors' sides swapped\n"
          << "  left_motor: " << best.params.left_motor
          << "  # the motor (robot file's order) on the left side\n"
          << "  right_motor: " << best.params.right_motor
          << "  # the motor on the right side (a robot's other motors stay off)\n"
          << "# best gains for each nominal PWM on the tuning seeds (the error-speed front):\n"
          << "# pwm_nominal, gain, scale_factor, rms_cross_track_mm, rms_heading_rad, speed_mm_s\n";
      for (const Candidate& c : front) {
        out << "#   " << c.params.pwm_nominal << ", " << c.params.gain << ", "
            << c.params.scale_factor << ", " << c.summary.mean_rms_cross_track * 1e3 << ", "
            << c.summary.mean_rms_heading << ", " << c.summary.mean_speed * 1e3 << "\n";
      }
      if (!out) throw std::runtime_error(o.write_file + ": cannot write");
      std::cout << "wrote " << o.write_file << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "prismbot_tune_diff_drive: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
