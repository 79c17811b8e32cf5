// prismbot_tune_diff_drive: the baseline tuned as carefully as a learned
// controller will be. A grid search over nominal PWM, gain and scale factor on
// tuning seeds (101.. by default, never the evaluation's 1..10); prints the best
// gains for each nominal PWM (the error-speed front) and writes the most accurate
// of those that reach --min-speed (default 20 mm/s, half the robot's top speed:
// slower is always more accurate, so accuracy alone would pick a crawl).
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "prismbot/eval/batch.h"
#include "prismbot/eval/eval_options.h"

namespace {

const char* const kUsage =
    "usage: prismbot_tune_diff_drive [options] [--write FILE]\n"
    "Grid search of the differential-drive gains on the simulated robot; takes the\n"
    "options of prismbot_eval (seeds default to 10 tuning seeds from 101; not --json,\n"
    "--trajectory, --ablation or --plant-family), and\n"
    "  --min-speed V   m/s the chosen gains must reach on average [0.02]\n"
    "  --assignments   tune every assignment of the robot's motors to the two sides\n"
    "                  (both signs) and keep the best, or say that none completes\n";

struct Candidate {
  prismbot::control::DiffDriveParams params;
  prismbot::eval::BatchSummary summary;
};

// config/... for the package's own files, so the written file does not name this checkout.
std::string shortName(const std::string& file) {
  const std::string dir = prismbot::eval::defaultConfigDir() + "/";
  return file.rfind(dir, 0) == 0 ? "config/" + file.substr(dir.size()) : file;
}

struct Tuned {
  std::vector<Candidate> front;  // the best gains per nominal PWM
  Candidate best;                // the most accurate at the minimum speed; infinite: none
};

// The grid search of one assignment of motors to sides (spec's diff_drive).
Tuned tune(prismbot::eval::EpisodeSpec spec, const prismbot::control::Path& path,
           const std::vector<std::uint64_t>& seeds, double min_speed, bool print) {
  using namespace prismbot;
  const std::vector<double> nominals = {16000, 18000, 20000, 22000, 24000, 26000, 28000, 30000};
  // Per nominal PWM: a wide coarse grid (log-spaced), then a finer one around its best.
  const std::vector<double> coarse_gains = {5000, 10000, 20000, 40000, 80000, 160000};
  const std::vector<double> coarse_scales = {15, 25, 40, 60, 90, 135};
  const std::vector<double> refine = {0.7, 0.85, 1.0, 1.2, 1.4};
  Tuned t;
  t.best.summary.mean_rms_cross_track = std::numeric_limits<double>::infinity();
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
      if (print) std::cout << nominal << "  (no gains complete the path)\n";
      continue;
    }
    if (print) {
      std::cout << nominal << "  " << local.params.gain << "  " << local.params.scale_factor << "  "
                << local.summary.mean_rms_cross_track * 1e3 << "  "
                << local.summary.mean_rms_heading << "  " << local.summary.mean_speed * 1e3 << "\n";
    }
    t.front.push_back(local);
    if (local.summary.mean_speed >= min_speed &&
        local.summary.mean_rms_cross_track < t.best.summary.mean_rms_cross_track) {
      t.best = local;
    }
  }
  return t;
}

void writeParams(const std::string& file, const Tuned& tuned, const prismbot::eval::EvalOptions& o,
                 std::size_t seeds, bool assignments) {
  const Candidate& best = tuned.best;
  std::ofstream out(file);
  out << "# Differential-drive baseline (thesis Algorithm 1), tuned by\n"
      << "#   prismbot_tune_diff_drive" << (assignments ? " --assignments" : "") << " --write "
      << o.write_file << "\n"
      << "# on plant " << shortName(o.plant_file) << ", " << seeds << " tuning seeds from "
      << o.first_seed << ", grid of nominal PWM x gain x scale factor;\n"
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
  for (const Candidate& c : tuned.front) {
    out << "#   " << c.params.pwm_nominal << ", " << c.params.gain << ", " << c.params.scale_factor
        << ", " << c.summary.mean_rms_cross_track * 1e3 << ", " << c.summary.mean_rms_heading
        << ", " << c.summary.mean_speed * 1e3 << "\n";
  }
  if (!out) throw std::runtime_error(file + ": cannot write");
  std::cout << "wrote " << file << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  try {
    // --assignments is this tool's; the rest are prismbot_eval's.
    bool assignments = false;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
      if (std::string(argv[i]) == "--assignments") {
        assignments = true;
      } else {
        args.push_back(argv[i]);
      }
    }
    const eval::EvalOptions o =
        eval::parseEvalOptions(static_cast<int>(args.size()), args.data(), kUsage, true);
    const control::Path path = eval::loadPath(o);
    eval::EpisodeSpec spec = eval::makeSpec(o);
    const std::vector<std::uint64_t> seeds = eval::seedList(o);
    const int motors = spec.strategy.diff_drive.motors;

    Tuned tuned;
    if (!assignments) {
      std::cout << "nominal  gain  scale  rms_cte_mm  rms_heading_rad  speed_mm_s  (best per "
                   "nominal)\n";
      tuned = tune(spec, path, seeds, o.min_speed, true);
    } else {
      // Every ordered pair of motors as (left side, right side): the reversed
      // pair is the other sign (steer_sign -1), so the sign stays +1.
      tuned.best.summary.mean_rms_cross_track = std::numeric_limits<double>::infinity();
      std::cout << "left_motor right_motor  best: nominal gain scale rms_cte_mm speed_mm_s\n";
      for (int l = 0; l < motors; ++l) {
        for (int r = 0; r < motors; ++r) {
          if (l == r) continue;
          spec.strategy.diff_drive.left_motor = l;
          spec.strategy.diff_drive.right_motor = r;
          spec.strategy.diff_drive.steer_sign = 1;
          const Tuned t = tune(spec, path, seeds, o.min_speed, false);
          std::cout << l << " " << r << "  ";
          if (!std::isfinite(t.best.summary.mean_rms_cross_track)) {
            std::cout << "(no gains complete the path at the minimum speed)\n";
            continue;
          }
          const Candidate& b = t.best;
          std::cout << b.params.pwm_nominal << " " << b.params.gain << " " << b.params.scale_factor
                    << " " << b.summary.mean_rms_cross_track * 1e3 << " "
                    << b.summary.mean_speed * 1e3 << "\n";
          if (!o.write_file.empty()) {
            // FILE.yaml -> FILE_sides_<left>_<right>.yaml, each assignment's own gains.
            std::string each = o.write_file;
            const std::size_t dot = each.rfind(".yaml");
            each = (dot == std::string::npos ? each : each.substr(0, dot)) + "_sides_" +
                   std::to_string(l) + "_" + std::to_string(r) + ".yaml";
            writeParams(each, t, o, seeds.size(), true);
          }
          if (b.summary.mean_rms_cross_track < tuned.best.summary.mean_rms_cross_track) tuned = t;
        }
      }
    }
    const Candidate& best = tuned.best;
    if (!std::isfinite(best.summary.mean_rms_cross_track)) {
      throw std::runtime_error(
          assignments ? "no assignment of motors to sides completes the path on every seed at the "
                        "minimum speed"
                      : "no gains completed the path on every seed at the minimum speed");
    }
    std::cout << "best: left_motor " << best.params.left_motor << ", right_motor "
              << best.params.right_motor << ", pwm_nominal " << best.params.pwm_nominal << ", gain "
              << best.params.gain << ", scale_factor " << best.params.scale_factor << ": "
              << best.summary.mean_rms_cross_track * 1e3 << " mm RMS at "
              << best.summary.mean_speed * 1e3 << " mm/s\n";
    if (!o.write_file.empty()) writeParams(o.write_file, tuned, o, seeds.size(), assignments);
  } catch (const std::exception& e) {
    std::cerr << "prismbot_tune_diff_drive: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
