// prismbot_bench_mdp: the planner's full solve on the reference problem (41 x 41
// positions x 36 headings, 16 actions, 10 steps, discount 0.9, Gaussian
// successors from a learned table), timed on one core, and the same solve by
// the plain numpy baseline (src/prismbot/bench_mdp_numpy.py) in the same run.
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "prismbot/control/path.h"
#include "prismbot/eval/eval_options.h"
#include "prismbot/planner/grid_solver.h"
#include "prismbot/planner/motion_model.h"

namespace {

template <typename T>
void writeRaw(const std::string& path, const std::vector<T>& v) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(T)));
  if (!out) throw std::runtime_error("cannot write " + path);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot;
  using namespace prismbot::control;
  using namespace prismbot::planner;
  try {
    std::string model_file =
        eval::defaultConfigDir() + "/models/recovered_table_5_1_gaussian_table.yaml";
    // 200 solves, about half a second: a median a passing stall of the machine does not move.
    int repeats = 200, numpy_repeats = 3;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--model" && i + 1 < argc) {
        model_file = argv[++i];
      } else if (a == "--repeats" && i + 1 < argc) {
        repeats = std::max(1, std::atoi(argv[++i]));
      } else if (a == "--numpy-repeats" && i + 1 < argc) {
        numpy_repeats = std::max(1, std::atoi(argv[++i]));
      } else {
        std::cout << "usage: prismbot_bench_mdp [--model FILE] [--repeats N] [--numpy-repeats N]\n";
        return a == "-h" || a == "--help" ? 0 : 2;
      }
    }
    const auto model = loadMotionModel(model_file);
    std::vector<StepGaussian> steps;
    std::vector<MotorPwm> actions = model->measuredPairs();
    if (actions.empty()) {
      for (unsigned l = 0; l <= 30000; l += 10000) {
        for (unsigned r = 0; r <= 30000; r += 10000) actions.push_back(MotorPwm{l, r});
      }
    }
    for (const MotorPwm& a : actions) steps.push_back(model->predict(a));

    GridProblem p;  // the reference problem
    p.grid.nx = 41, p.grid.ny = 41, p.grid.nh = 36, p.grid.cell = 0.006;
    p.actions = static_cast<int>(steps.size());
    p.stencils = buildSeparableStencils(p.grid, steps);
    p.discount = 0.9;
    p.horizon = 10;
    // The thesis' cost around the figure-8's right lobe tip.
    const Path path = Path::figureEight(0.3, 0.3);
    p.grid.origin_x = 0.3 - 20 * p.grid.cell;
    p.grid.origin_y = -20 * p.grid.cell;
    for (int ih = 0; ih < p.grid.nh; ++ih) {
      for (int iy = 0; iy < p.grid.ny; ++iy) {
        for (int ix = 0; ix < p.grid.nx; ++ix) {
          const PathProjection pr = path.nearestInRange(
              {p.grid.origin_x + ix * p.grid.cell, p.grid.origin_y + iy * p.grid.cell}, -0.4, 0.4);
          p.state_cost.push_back(100.0 * pr.distance +
                                 std::abs(wrapAngle(p.grid.headingOf(ih) - pr.heading)));
        }
      }
    }
    for (const MotorPwm& a : actions) {
      const double sum = static_cast<double>(a.left) + a.right;
      p.action_cost.push_back(std::exp(sum > 0 ? std::min(20000.0 / sum, 50.0) : 50.0));
    }
    // One core, literally: the solves (and numpy, which inherits it) stay on
    // the CPU this started on instead of migrating mid-solve.
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu(), &one);
    if (sched_setaffinity(0, sizeof one, &one) != 0)
      std::perror("prismbot_bench_mdp: sched_setaffinity");
    GridSolver solver(p);
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      solver.solve();
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const double median = percentile(times, 0.5), p95 = percentile(times, 0.95);
    const std::size_t full_backups = solver.backups();
    const std::vector<float> full_value = solver.value();
    // What the controller runs: only what the robot's state can reach.
    const int start = p.grid.index(20, 20, 27);
    std::vector<double> from_times;
    for (int i = 0; i < repeats; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      solver.solveFrom(start);
      from_times.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const float at_start = full_value[static_cast<std::size_t>(start)];
    if (!(std::abs(solver.value()[static_cast<std::size_t>(start)] - at_start) <=
          1e-6f * std::abs(at_start))) {
      throw std::runtime_error("the reachable-set solve differs from the full solve at its start");
    }

    // Export the same MDP, state by state with the edge clamp, for numpy.
    char dir_template[] = "/tmp/prismbot_bench_mdp_XXXXXX";
    const std::string dir = mkdtemp(dir_template);
    const Stencils merged = combine(p.stencils, p.grid.nh);
    std::size_t entries = 0;
    for (const auto& s : merged) entries = std::max(entries, s.size());
    const std::size_t S = static_cast<std::size_t>(p.grid.states()), A = steps.size();
    std::vector<std::int32_t> succ(A * S * entries, 0);
    std::vector<double> prob(A * S * entries, 0.0);
    for (int ih = 0; ih < p.grid.nh; ++ih) {
      for (int iy = 0; iy < p.grid.ny; ++iy) {
        for (int ix = 0; ix < p.grid.nx; ++ix) {
          const std::size_t s = static_cast<std::size_t>(p.grid.index(ix, iy, ih));
          for (std::size_t a = 0; a < A; ++a) {
            const auto& st = merged[static_cast<std::size_t>(ih) * A + a];
            for (std::size_t e = 0; e < st.size(); ++e) {
              succ[(a * S + s) * entries + e] = successor(p.grid, ix, iy, ih, st[e]);
              prob[(a * S + s) * entries + e] = st[e].p;
            }
          }
        }
      }
    }
    writeRaw(dir + "/successors.int32", succ);
    writeRaw(dir + "/probabilities.float64", prob);
    writeRaw(dir + "/state_cost.float64", p.state_cost);
    writeRaw(dir + "/action_cost.float64", p.action_cost);
    writeRaw(dir + "/value_cpp.float64", std::vector<double>(full_value.begin(), full_value.end()));
    std::ofstream(dir + "/meta.json")
        << "{\"states\": " << S << ", \"actions\": " << A << ", \"entries\": " << entries
        << ", \"discount\": " << p.discount << ", \"horizon\": " << p.horizon << "}\n";
    // One core for numpy too.
    const std::string cmd =
        "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 /usr/bin/python3 " PRISMBOT_SCRIPTS_DIR
        "/bench_mdp_numpy " +
        dir + " " + std::to_string(numpy_repeats);
    FILE* py = popen(cmd.c_str(), "r");
    if (!py) throw std::runtime_error("cannot run the numpy baseline");
    char buffer[512] = {0};
    std::string reply;
    while (fgets(buffer, sizeof buffer, py)) reply += buffer;
    const int status = pclose(py);
    std::system(("rm -rf " + dir).c_str());
    auto field = [&](const std::string& key) {
      const std::size_t at = reply.find("\"" + key + "\": ");
      if (status != 0 || at == std::string::npos) {
        throw std::runtime_error(
            "the numpy baseline failed (is src/prismbot on PYTHONPATH? source "
            "the workspace): " +
            reply);
      }
      return std::atof(reply.c_str() + at + key.size() + 4);
    };
    const double np_median = field("median_s"), np_p95 = field("p95_s"),
                 diff = field("max_rel_diff");
    std::printf(
        "reference problem: %d x %d positions x %d headings, %zu actions, %d steps, discount %.1f, "
        "%.1f successors per state-action on average (%.1f + %.1f in the separable kernels)\n",
        p.grid.nx, p.grid.ny, p.grid.nh, A, p.horizon, p.discount,
        [&] {
          double k = 0;
          for (const auto& s : merged) k += static_cast<double>(s.size());
          return k / static_cast<double>(merged.size());
        }(),
        [&] {
          double k = 0;
          for (const auto& s : p.stencils.plane) k += static_cast<double>(s.size());
          return k / static_cast<double>(p.stencils.plane.size());
        }(),
        [&] {
          double k = 0;
          for (const auto& s : p.stencils.heading) k += static_cast<double>(s.size());
          return k / static_cast<double>(p.stencils.heading.size());
        }());
    std::printf(
        "C++ stencil backward induction: median %.3f ms, p95 %.3f ms (%d solves, one core)\n",
        median * 1e3, p95 * 1e3, repeats);
    std::printf(
        "C++ from the robot's state:     median %.3f ms, p95 %.3f ms (%.0f %% of the backups; "
        "the controller's solve)\n",
        percentile(from_times, 0.5) * 1e3, percentile(from_times, 0.95) * 1e3,
        100.0 * static_cast<double>(solver.backups()) / static_cast<double>(full_backups));
    std::printf(
        "numpy baseline:                 median %.1f ms, p95 %.1f ms (%d solves, one core)\n",
        np_median * 1e3, np_p95 * 1e3, numpy_repeats);
    std::printf(
        "ratio numpy / C++ full solve (median): %.1f x; largest relative value difference %.2e\n",
        np_median / median, diff);
    const double from_median = percentile(from_times, 0.5);
    auto verdict = [&](double t) {
      return t <= 2.78e-3 && np_median / t >= 50 ? "met" : "not met";
    };
    std::printf(
        "target median <= 2.78 ms (one 360 Hz frame) and >= 50 x numpy: every state %s "
        "(%.2f ms, %.0f x); from the robot's state %s (%.2f ms, %.0f x)\n",
        verdict(median), median * 1e3, np_median / median, verdict(from_median), from_median * 1e3,
        np_median / from_median);
    if (!(diff < 1e-5))
      throw std::runtime_error("C++ and numpy values differ: not the same problem");
  } catch (const std::exception& e) {
    std::cerr << "prismbot_bench_mdp: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
