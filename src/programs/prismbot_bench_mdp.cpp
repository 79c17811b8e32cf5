// prismbot_bench_mdp: the planner's speed on the problems the controller
// really solves, on one core. For each shipped configuration (config/mdp.yaml:
// a new command at every pose; config/mdp_step.yaml: one per model step) and
// each model the main job fits (the table and the network): the controller's
// solve from the robot's state (MdpStrategy::decide, every pose of a closed
// loop on the simulated robot, its time charged as prismbot_eval does), the
// same with the exact solve (coarse_from 0), and, on one of its problems, the
// full solve of every state by the fast solver, by plain C++ loops and by the
// fastest numpy (src/prismbot/bench/bench_mdp_numpy.py, run in the same process
// tree), with the largest value difference from each. Then the reference
// problem of earlier versions (6 mm cells, 36 headings, the Table 5.1 model),
// for continuity.
#include <sched.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

#include "prismbot/common/command_line.h"
#include "prismbot/common/share_dir.h"
#include "prismbot/eval/eval_options.h"
#include "prismbot/eval/planner_bench.h"
#include "prismbot/planner/grid_solver.h"
#include "prismbot/sim/plant_solver.h"

namespace {

using namespace prismbot;

const char* const kUsage =
    "usage: prismbot_bench_mdp [--table FILE] [--network FILE] [--seconds S] [--step-seconds S]\n"
    "                          [--repeats N] [--numpy-repeats N] [--no-baselines]\n"
    "  --table, --network FILE  the models   [config/models/main_job_{gaussian_table,mlp}.yaml]\n"
    "  --seconds S        simulated seconds of the every-pose runs (120 solves a second) [20]\n"
    "  --step-seconds S   simulated seconds of the one-per-step runs (2 solves a second) [150]\n"
    "  --repeats N        full solves timed by the fast solver              [50]\n"
    "  --numpy-repeats N  solves timed per numpy variant and by plain C++ loops [3]\n"
    "  --no-baselines     only the controller's solves\n";

double seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string ms(double s, const char* format = "%.3f") {
  char text[32];
  std::snprintf(text, sizeof text, format, s * 1e3);
  return text;
}

struct Baselines {
  eval::Percentiles fast;  // the fast solver, every state
  double plain = 0, plain_diff = 0;
  std::map<std::string, std::pair<double, double>> numpy;  // variant: median s, largest diff
  std::string best;                                        // the fastest numpy variant
};

// The full solve of every state of `p` by the fast solver, plain loops and numpy.
Baselines runBaselines(const planner::GridProblem& p, int repeats, int numpy_repeats) {
  Baselines b;
  planner::GridSolver solver(p);
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    solver.solve();
    times.push_back(seconds(t0));
  }
  b.fast = eval::percentiles(times);
  const std::vector<float> values = solver.value();
  std::vector<double> plain_times;
  std::vector<double> plain;
  for (int i = 0; i < numpy_repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    plain = eval::plainLoopSolve(p);
    plain_times.push_back(seconds(t0));
  }
  b.plain = eval::percentiles(plain_times).median;
  for (std::size_t s = 0; s < plain.size(); ++s) {
    b.plain_diff =
        std::max(b.plain_diff, std::abs(plain[s] - values[s]) / std::max(1.0, std::abs(plain[s])));
  }
  char dir_template[] = "/tmp/prismbot_bench_mdp_XXXXXX";
  const char* made = mkdtemp(dir_template);
  if (!made) throw std::runtime_error("cannot make a temporary directory");
  const std::string dir = made;
  eval::exportForNumpy(p, values, dir);
  // One core for numpy too (it inherits this process's affinity).
  const std::string cmd = "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 /usr/bin/python3 " +
                          programDir() + "/bench_mdp_numpy " + dir + " " +
                          std::to_string(numpy_repeats);
  FILE* py = popen(cmd.c_str(), "r");
  if (!py) throw std::runtime_error("cannot run the numpy baseline");
  char buffer[1024] = {0};
  std::string reply;
  while (fgets(buffer, sizeof buffer, py)) reply += buffer;
  const int status = pclose(py);
  std::system(("rm -rf " + dir).c_str());
  if (status != 0) {
    throw std::runtime_error(
        "the numpy baseline failed (is src/prismbot on PYTHONPATH? source the workspace): " +
        reply);
  }
  double best = INFINITY;
  for (const char* v : {"slices", "csr", "stacked"}) {
    const std::size_t at = reply.find("\"" + std::string(v) + "\"");
    if (at == std::string::npos) throw std::runtime_error("numpy baseline reply: " + reply);
    auto field = [&](const std::string& key) {
      const std::size_t f = reply.find("\"" + key + "\": ", at);
      return std::atof(reply.c_str() + f + key.size() + 4);
    };
    b.numpy[v] = {field("median_s"), field("max_rel_diff")};
    if (b.numpy[v].first < best) best = b.numpy[v].first, b.best = v;
  }
  for (const auto& [name, r] : b.numpy) {
    if (!(r.second < 1e-4)) {
      throw std::runtime_error("numpy (" + name +
                               ") and the C++ values differ: not the same problem");
    }
  }
  if (!(b.plain_diff < 1e-4)) throw std::runtime_error("plain loops and the C++ values differ");
  return b;
}

void printBaselines(const Baselines& b, double controller_median) {
  std::printf(
      "  every state, exact: fast solver median %s ms; plain C++ loops %s ms (%.0f x); "
      "largest value difference %.1e\n",
      ms(b.fast.median).c_str(), ms(b.plain, "%.0f").c_str(), b.plain / b.fast.median,
      b.plain_diff);
  std::printf("  numpy float32:");
  for (const auto& [name, r] : b.numpy) {
    std::printf(" %s %s ms (diff %.1e);", name.c_str(), ms(r.first, "%.0f").c_str(), r.second);
  }
  const double np = b.numpy.at(b.best).first;
  std::printf(
      "\n  fastest numpy (%s) / fast solver, the same work: %.0f x; / the controller's "
      "solve: %.0f x\n",
      b.best.c_str(), np / b.fast.median, np / controller_median);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string config = eval::defaultConfigDir();
    std::string table = config + "/models/main_job_gaussian_table.yaml";
    std::string network = config + "/models/main_job_mlp.yaml";
    double every_pose_seconds = 20, step_seconds = 150;
    int repeats = 50, numpy_repeats = 3;
    bool baselines = true;
    const auto count = [](int& n, const char* name) {
      return [&n, name](const std::string& v) {
        n = static_cast<int>(wholeNumber(name, v, 1, 1000000));
      };
    };
    const auto span = [](double& s, const char* name) {
      return [&s, name](const std::string& v) { s = realNumber(name, v, 1, 1e5); };
    };
    CommandLine cl(kUsage);
    cl.option("--table", table)
        .option("--network", network)
        .option("--seconds", span(every_pose_seconds, "--seconds"))
        .option("--step-seconds", span(step_seconds, "--step-seconds"))
        .option("--repeats", count(repeats, "--repeats"))
        .option("--numpy-repeats", count(numpy_repeats, "--numpy-repeats"))
        .flag("--no-baselines", [&] { baselines = false; });
    if (!cl.parse(argc, argv)) return 0;
    // One core, literally: the solves (and numpy, which inherits it) stay on
    // the CPU this started on instead of migrating mid-solve.
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu(), &one);
    if (sched_setaffinity(0, sizeof one, &one) != 0)
      std::perror("prismbot_bench_mdp: sched_setaffinity");

    const sim::PlantConfig plant = sim::loadSolvedPlant(config + "/plant_default.yaml");
    struct Row {
      std::string label;
      eval::Percentiles runs, exact;
      double ratio = 0;
    };
    std::vector<Row> rows;
    for (const char* file : {"mdp.yaml", "mdp_step.yaml"}) {
      for (const auto& [kind, model] : {std::pair{"table", table}, std::pair{"network", network}}) {
        eval::EpisodeSpec spec = eval::controllerSpec(config + "/" + file, model, plant);
        // The solve itself, at every decision: mdp.yaml reuses a solve between
        // poses (replan_period), and its amortised cost per pose is
        // scripts/fleet_experiment's (docs/results/2026-12-24-every-pose-fleet.md).
        spec.strategy.mdp.replan_period = 0;
        const control::MdpParams& m = spec.strategy.mdp;
        const bool every_pose = spec.follower.command_period == 0;
        const double run_s = every_pose ? every_pose_seconds : step_seconds;
        const planner::GridProblem problem = eval::controllerProblem(spec);
        Row row;
        row.label = std::string(file) + ", " + kind;
        std::printf("== config/%s, %s (%s): %s\n", file, kind, model.c_str(),
                    every_pose ? "a new command at every pose, decision instant"
                               : "one command per model step, decision held");
        std::printf(
            "  grid %d x %d x %d at %.1f mm, %d actions, horizon %d; coarse from step %d "
            "(cells x%d, headings x%d)\n",
            m.grid.nx, m.grid.ny, m.grid.nh, m.grid.cell * 1e3, problem.actions, m.horizon,
            m.coarse.from, m.coarse.cell_factor, m.coarse.heading_factor);
        row.runs = eval::timeController(spec, run_s);
        eval::EpisodeSpec exact = spec;
        exact.strategy.mdp.coarse.from = 0;
        row.exact = eval::timeController(exact, run_s);
        std::printf(
            "  the controller's solve (%zu decisions of a %.0f s figure-8 run): median %s "
            "ms, p95 %s ms, max %s ms\n",
            row.runs.count, run_s, ms(row.runs.median).c_str(), ms(row.runs.p95).c_str(),
            ms(row.runs.max).c_str());
        std::printf(
            "  the same, exact solve (coarse_from 0):          median %s ms, p95 %s ms, "
            "max %s ms (%.1f x slower)\n",
            ms(row.exact.median).c_str(), ms(row.exact.p95).c_str(), ms(row.exact.max).c_str(),
            row.exact.median / row.runs.median);
        if (baselines) {
          const Baselines b = runBaselines(problem, repeats, numpy_repeats);
          printBaselines(b, row.runs.median);
          row.ratio = b.numpy.at(b.best).first / row.runs.median;
        }
        std::fflush(stdout);
        rows.push_back(row);
      }
    }

    // The reference problem of earlier versions: the Table 5.1 model on 6 mm
    // cells and 36 headings, the thesis' cost around the figure-8's lobe tip.
    {
      const auto model =
          planner::loadMotionModel(config + "/models/recovered_table_5_1_gaussian_table.yaml");
      std::vector<planner::StepGaussian> steps;
      for (const MotorPwm& a : model->measuredPairs()) steps.push_back(model->predict(a));
      planner::GridProblem p;
      p.grid.nx = 41, p.grid.ny = 41, p.grid.nh = 36, p.grid.cell = 0.006;
      p.actions = static_cast<int>(steps.size());
      p.stencils = planner::buildSeparableStencils(p.grid, steps);
      const control::Path path = control::Path::figureEight(0.3, 0.3);
      p.grid.origin_x = 0.3 - 20 * p.grid.cell, p.grid.origin_y = -20 * p.grid.cell;
      for (int ih = 0; ih < p.grid.nh; ++ih) {
        for (int iy = 0; iy < p.grid.ny; ++iy) {
          for (int ix = 0; ix < p.grid.nx; ++ix) {
            const control::PathProjection pr = path.nearestInRange(
                {p.grid.origin_x + ix * p.grid.cell, p.grid.origin_y + iy * p.grid.cell}, -0.4,
                0.4);
            p.state_cost.push_back(100.0 * pr.distance +
                                   std::abs(wrapAngle(p.grid.headingOf(ih) - pr.heading)));
          }
        }
      }
      for (const MotorPwm& a : model->measuredPairs()) {
        const double sum = a.total();
        p.action_cost.push_back(std::exp(sum > 0 ? std::min(20000.0 / sum, 50.0) : 50.0));
      }
      planner::GridSolver solver(p);
      std::vector<double> from_times;
      for (int i = 0; i < 4 * repeats; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        solver.solveFrom(p.grid.index(20, 20, 27));
        from_times.push_back(seconds(t0));
      }
      const eval::Percentiles from = eval::percentiles(from_times);
      std::printf(
          "== reference problem (earlier versions' benchmark): 41 x 41 x 36 at 6 mm, %d "
          "actions of the Table 5.1 model, horizon 10\n",
          p.actions);
      std::printf("  solve from a state (exact): median %s ms, p95 %s ms\n",
                  ms(from.median).c_str(), ms(from.p95).c_str());
      if (baselines) printBaselines(runBaselines(p, repeats, numpy_repeats), from.median);
    }

    std::printf(
        "\nsummary, one core (target: median <= 2.78 ms, one 360 Hz frame; p95 <= 8.3 ms, "
        "one 120 Hz frame; goal: median < 1 ms)\n");
    std::printf("  %-24s %10s %10s %10s %14s %12s  %s\n", "configuration", "median_ms", "p95_ms",
                "max_ms", "exact_median", "numpy_ratio", "verdict");
    bool all_met = true;
    for (const Row& r : rows) {
      const bool met = r.runs.median <= 2.78e-3 && r.runs.p95 <= 8.3e-3;
      all_met = all_met && met;
      std::printf("  %-24s %10s %10s %10s %14s %12s  %s%s\n", r.label.c_str(),
                  ms(r.runs.median).c_str(), ms(r.runs.p95).c_str(), ms(r.runs.max).c_str(),
                  ms(r.exact.median).c_str(),
                  r.ratio > 0 ? (std::to_string(static_cast<int>(r.ratio)) + " x").c_str() : "-",
                  met ? "met" : "NOT MET", r.runs.median < 1e-3 ? ", goal met" : "");
    }
    std::printf("targets %s\n", all_met ? "met for every configuration" : "NOT met");
  } catch (const std::exception& e) {
    std::cerr << "prismbot_bench_mdp: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
