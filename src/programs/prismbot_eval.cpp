// prismbot_eval: runs a controller against the simulated Prism bot for several
// seeds, from the same start poses for every controller, without a ROS master.
#include <iostream>

#include "prismbot/eval/batch.h"
#include "prismbot/eval/eval_options.h"
#include "prismbot/eval/trajectory.h"
#include "prismbot/sim/plant_family.h"
#include "prismbot/sim/plant_solver.h"

namespace {

const char* const kUsage =
    "usage: prismbot_eval [options]\n"
    "Runs a controller against the simulated Prism bot and prints RMS cross-track error,\n"
    "RMS heading error, mean speed along the path and laps per seed and on average.\n\n"
    "  --controller NAME      strategy (diff_drive, mdp)            [diff_drive]\n"
    "  --model FILE           learned model for mdp (prismbot-model/1)\n"
    "  --params FILE          strategy parameters (YAML)  [config/<controller>.yaml, or\n"
    "                         <controller>_step.yaml with a command period]\n"
    "  --plant FILE           simulated robot (YAML)                [config/plant_default.yaml]\n"
    "  --no-solve             run the plant file unsolved (its observed table with the noise's\n"
    "                         analytic correction; no solve: a design search's fast look)\n"
    "  --path FILE            path, CSV or YAML of x, y in metres   [figure-8]\n"
    "  --closed, --open       the path file is closed / open (a CSV: closed when it ends\n"
    "                         where it begins)\n"
    "  --figure8-size A B     figure-8 half-width and height, m     [0.3 0.3]\n"
    "  --seeds N              number of seeds                       [10]\n"
    "  --first-seed K         first seed                            [1]\n"
    "  --laps L               path lengths to cover per run         [1]\n"
    "  --start-facing F       body: start with the robot's x axis along the path; travel:\n"
    "                         with its direction of travel (the plant's longest straight\n"
    "                         step, common/travel_direction.h) [body]\n"
    "  --command-period S     hold each command S seconds (0: a new one at every pose) [0]\n"
    "  --planner-time T       charge the MDP planner's solves: measured (each solve's wall time\n"
    "                         on this machine, sent when it ends, as the live controller's\n"
    "                         worker), SECONDS per solve, or 0 (instant) [measured]\n"
    "  --disable EFFECT       switch a plant effect off (noise, spin_up, latency, battery,\n"
    "                         floor, lurch, or all of them); repeatable\n"
    "  --ablation             also run with each effect switched off alone\n"
    "  --plant-family FILE    run on K members of a plant family (config/plant_family.yaml)\n"
    "                         and report each, their mean and the worst member\n"
    "  --members K            members of the family to run      [the family file's]\n"
    "  --json                 print JSON instead of a table\n"
    "  --trajectory FILE      write every run's poses (and the path) to FILE as CSV\n"
    "  --session-trace FILE   write the MDP's session estimates (session_model) to FILE as CSV\n"
    "  --calibrate MODEL      calibrate the rig before each run against MODEL (the body's\n"
    "                         heading offset, eval/calibration.h) and correct the poses by it\n"
    "  --pose-source S        mocap: the follower takes the motion capture's poses; estimator:\n"
    "                         the pose estimator's (mocap, gyro and the model's step fused;\n"
    "                         docs/estimator.md), as experiment.launch estimator:=true [mocap]\n"
    "  --estimator-model FILE the estimator's learned model              [--model]\n"
    "  --no-gyro              the estimator without the simulated IMU's yaw rate\n"
    "  --max-position-sd MM   an estimate more doubtful than this is not taken  [3]\n"
    "  --occlusion S          hide the markers S seconds at a random time in every interval\n"
    "                         (0: never)                                [0]\n"
    "  --occlusion-interval S                                           [5]\n"
    "  --mocap-latency S      the motion capture's exposure-to-host latency  [the plant's]\n";

// Each member of the family, then their mean and the worst member (by RMS
// cross-track error): a controller that wins only on one guessed robot shows.
int runFamily(const prismbot::eval::EvalOptions& o, const prismbot::eval::EpisodeSpec& spec,
              const prismbot::control::Path& path, const std::vector<std::uint64_t>& seeds) {
  using namespace prismbot;
  const sim::PlantFamily family = sim::loadPlantFamily(o.family_file);
  const int k = o.members > 0 ? o.members : family.members;
  std::vector<eval::BatchSummary> members;
  int rejected = 0;
  for (int i = 0; i < k; ++i) {
    eval::EpisodeSpec s = spec;
    const sim::FamilyMember m = sim::drawMember(family, i);
    rejected += m.rejected;
    s.plant = m.plant;
    members.push_back(
        eval::runBatch(s, path, seeds, o.controller + " member " + std::to_string(i)));
    if (!o.json) {
      std::cerr << "member " << i << ":";
      for (std::size_t r = 0; r < family.ranges.size(); ++r)
        std::cerr << " " << family.ranges[r].name << "=" << m.values[r];
      std::cerr << "\n";
    }
  }
  // The mean of members: every member's runs as one batch (each member has
  // the same seeds, so its means are the members' means averaged; its spread
  // is over every run of every member).
  eval::BatchSummary mean, worst = members.front();
  mean.label = o.controller + " mean of members";
  for (const eval::BatchSummary& b : members) {
    mean.wall_time += b.wall_time;
    mean.runs.insert(mean.runs.end(), b.runs.begin(), b.runs.end());
    if (b.mean_rms_cross_track > worst.mean_rms_cross_track) worst = b;
  }
  eval::summariseRuns(mean, spec.planner_time.describe());
  worst.label =
      o.controller + " worst member (" + worst.label.substr(worst.label.rfind(' ') + 1) + ")";
  std::vector<eval::BatchSummary> all = members;
  if (!o.session_file.empty()) eval::writeSessionTraces(o.session_file, members);
  all.push_back(mean);
  all.push_back(worst);
  if (o.json) {
    eval::printJson(std::cout, all);
    return 0;
  }
  std::cout << "plant family " << o.family_file << ": " << k << " members (" << rejected
            << " draws rejected for not reproducing the observed table), path "
            << (o.path_file.empty() ? "figure-8" : o.path_file) << ", command period "
            << o.command_period << " s\n";
  eval::printTableHeader(std::cout);
  const bool senses = eval::reportsSenses(o);
  for (const eval::BatchSummary& b : all) {
    eval::printSummaryRow(std::cout, b);
    eval::printPlannerRow(std::cout, b);
    if (senses) eval::printStopsRow(std::cout, b);
  }
  std::cout << "simulated " << mean.sim_time << " s in " << mean.wall_time << " s\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  try {
    const eval::EvalOptions o = eval::parseEvalOptions(argc, argv, kUsage, false);
    const control::Path path = eval::loadPath(o);
    const eval::EpisodeSpec spec = eval::makeSpec(o);
    const std::vector<std::uint64_t> seeds = eval::seedList(o);

    std::vector<eval::BatchSummary> batches;
    if (!o.family_file.empty()) return runFamily(o, spec, path, seeds);
    batches.push_back(eval::runBatch(spec, path, seeds, o.controller));
    if (o.ablation) {
      for (const char* const* e = sim::effectNames(); *e; ++e) {
        eval::EpisodeSpec off = spec;
        sim::disableEffect(off.plant, *e);
        sim::solvePlant(off.plant);
        batches.push_back(eval::runBatch(off, path, seeds, o.controller + " -" + *e));
      }
    }
    if (!o.trajectory_file.empty()) eval::writeTrajectories(o.trajectory_file, path, batches);
    if (!o.session_file.empty()) eval::writeSessionTraces(o.session_file, batches);
    if (o.json) {
      eval::printJson(std::cout, batches);
      return 0;
    }
    std::cout << "plant " << o.plant_file << ", path "
              << (o.path_file.empty() ? "figure-8" : o.path_file) << " (" << path.length()
              << " m), command period " << o.command_period << " s\n";
    eval::printTableHeader(std::cout);
    eval::printSeedRows(std::cout, batches.front());
    const bool senses = eval::reportsSenses(o);
    for (const eval::BatchSummary& b : batches) {
      eval::printSummaryRow(std::cout, b);
      eval::printPlannerRow(std::cout, b);
      if (senses) eval::printStopsRow(std::cout, b);
    }
    double sim = 0, wall = 0;
    for (const eval::BatchSummary& b : batches) sim += b.sim_time, wall += b.wall_time;
    std::cout << "simulated " << sim << " s in " << wall << " s: " << sim / std::max(wall, 1e-9)
              << " x real time\n";
  } catch (const std::exception& e) {
    std::cerr << "prismbot_eval: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
