// The pieces of prismbot_bench_mdp: the controller's solves timed in the
// closed loop they run in, and the baselines the same problem is solved by.
#pragma once

#include <string>
#include <vector>

#include "prismbot/control/mdp_strategy.h"
#include "prismbot/eval/batch.h"
#include "prismbot/eval/episode.h"

namespace prismbot {
namespace eval {

// The MDP controller of a parameter file on a model, in the regime the file
// is for: decision instant -> a new command at every pose, held -> one per step.
EpisodeSpec controllerSpec(const std::string& params_file, const std::string& model_file,
                           const sim::PlantConfig& plant);

// Every decide() of a closed-loop run of `seconds` of simulated time on the
// figure-8 (seed 1), each solve's wall time charged as the evaluator does.
Percentiles timeController(EpisodeSpec spec, double seconds);

// The controller's planning problem at a pose near the figure-8's start: its
// grid, kernels and costs, as its first decision fills them.
planner::GridProblem controllerProblem(const EpisodeSpec& spec);

// The finite-horizon solve of every state in plain loops: per state, action
// and merged stencil entry (with the edge clamp), in double precision; no
// vectors, no pruning, no layout. The baseline a plain C++ port would be.
std::vector<double> plainLoopSolve(const planner::GridProblem& p);

// Writes the problem for src/prismbot/bench/bench_mdp_numpy.py into `dir`: meta.json,
// the separable kernels and the costs, and `values` (the C++ full solve) to compare.
void exportForNumpy(const planner::GridProblem& p, const std::vector<float>& values,
                    const std::string& dir);

}  // namespace eval
}  // namespace prismbot
