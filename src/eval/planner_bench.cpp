#include "prismbot/eval/planner_bench.h"

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace prismbot {
namespace eval {

EpisodeSpec controllerSpec(const std::string& params_file, const std::string& model_file,
                           const sim::PlantConfig& plant) {
  EpisodeSpec spec;
  spec.plant = plant;
  spec.strategy.name = "mdp";
  control::loadStrategyParams(params_file, spec.strategy);
  spec.strategy.mdp.model_file = model_file;
  spec.follower.command_period =
      spec.strategy.mdp.decision == "instant" ? 0.0 : spec.strategy.mdp.step;
  spec.planner_time = PlannerTime{};  // measured, as prismbot_eval
  return spec;
}

Percentiles timeController(EpisodeSpec spec, double seconds) {
  spec.laps = 1000;  // never completed: the run lasts `seconds`
  spec.max_time_per_lap = seconds / spec.laps;
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  const EpisodeResult r = runEpisode(spec, path, 1);
  return percentiles(r.planner.solve_s);
}

planner::GridProblem controllerProblem(const EpisodeSpec& spec) {
  control::MdpStrategy mdp(spec.strategy.mdp, planner::loadMotionModel(spec.strategy.mdp.model_file,
                                                                       spec.strategy.mdp.step));
  const control::Path path = control::Path::figureEight(0.3, 0.3);
  control::PathTracker tracker(path);
  const Pose2D pose = startPose(path, spec, 1);
  mdp.decide(0.0, pose, tracker.update(pose), path);
  return mdp.problem();
}

std::vector<double> plainLoopSolve(const planner::GridProblem& p) {
  const planner::GridSpec& g = p.grid;
  const planner::Stencils merged = planner::combine(p.stencils, g.nh);
  std::vector<double> v(static_cast<std::size_t>(g.states()), 0.0), next(v.size());
  if (!p.terminal.empty()) v = p.terminal;
  for (int stage = 0; stage < p.horizon; ++stage) {
    for (int ih = 0; ih < g.nh; ++ih) {
      for (int iy = 0; iy < g.ny; ++iy) {
        for (int ix = 0; ix < g.nx; ++ix) {
          double best = INFINITY;
          for (int a = 0; a < p.actions; ++a) {
            double q = p.action_cost[static_cast<std::size_t>(a)];
            for (const planner::StencilEntry& e :
                 merged[static_cast<std::size_t>(ih * p.actions + a)]) {
              q += p.discount * e.p *
                   v[static_cast<std::size_t>(planner::successor(g, ix, iy, ih, e))];
            }
            best = std::min(best, q);
          }
          const std::size_t s = static_cast<std::size_t>(g.index(ix, iy, ih));
          next[s] = p.state_cost[s] + best;
        }
      }
    }
    std::swap(v, next);
  }
  return v;
}

namespace {

template <typename T>
void writeRaw(const std::string& path, const std::vector<T>& v) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(T)));
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

void exportForNumpy(const planner::GridProblem& p, const std::vector<float>& values,
                    const std::string& dir) {
  std::vector<std::int32_t> plane_count, plane_dx, plane_dy, head_count, head_dh;
  std::vector<double> plane_p, head_p;
  for (const auto& k : p.stencils.plane) {  // [ih * actions + a]
    plane_count.push_back(static_cast<std::int32_t>(k.size()));
    for (const planner::PlaneEntry& e : k) {
      plane_dx.push_back(e.dx), plane_dy.push_back(e.dy), plane_p.push_back(e.p);
    }
  }
  for (const auto& k : p.stencils.heading) {  // [a]
    head_count.push_back(static_cast<std::int32_t>(k.size()));
    for (const planner::HeadingEntry& e : k) head_dh.push_back(e.dh), head_p.push_back(e.p);
  }
  writeRaw(dir + "/plane_count.int32", plane_count);
  writeRaw(dir + "/plane_dx.int32", plane_dx);
  writeRaw(dir + "/plane_dy.int32", plane_dy);
  writeRaw(dir + "/plane_p.float64", plane_p);
  writeRaw(dir + "/head_count.int32", head_count);
  writeRaw(dir + "/head_dh.int32", head_dh);
  writeRaw(dir + "/head_p.float64", head_p);
  writeRaw(dir + "/state_cost.float64", p.state_cost);
  writeRaw(dir + "/action_cost.float64", p.action_cost);
  writeRaw(dir + "/value_cpp.float64", std::vector<double>(values.begin(), values.end()));
  const nlohmann::json meta = {{"nx", p.grid.nx},        {"ny", p.grid.ny},
                               {"nh", p.grid.nh},        {"actions", p.actions},
                               {"discount", p.discount}, {"horizon", p.horizon}};
  std::ofstream(dir + "/meta.json") << meta.dump() << "\n";
}

}  // namespace eval
}  // namespace prismbot
