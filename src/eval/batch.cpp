#include "prismbot/eval/batch.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <thread>

namespace prismbot {
namespace eval {

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  p.median = at(0.5), p.p95 = at(0.95), p.max = v.back(), p.count = v.size();
  return p;
}

void summarisePlanner(BatchSummary& s, const std::string& time_charged) {
  s.solves = s.overruns = s.dropped = s.prepares = 0;
  std::vector<double> solves, prepares;
  for (const EpisodeResult& r : s.runs) {
    s.solves += r.planner.solves;
    s.overruns += r.planner.overruns;
    s.dropped += r.planner.dropped;
    s.prepares += r.planner.prepares;
    solves.insert(solves.end(), r.planner.solve_s.begin(), r.planner.solve_s.end());
    prepares.insert(prepares.end(), r.planner.prepare_s.begin(), r.planner.prepare_s.end());
  }
  if (solves.empty()) return;
  s.planner_time = time_charged;
  s.solve_time = percentiles(std::move(solves));
  if (!prepares.empty()) s.prepare_time = percentiles(std::move(prepares));
}

BatchSummary runBatch(const EpisodeSpec& spec, const control::Path& path,
                      const std::vector<std::uint64_t>& seeds, const std::string& label) {
  BatchSummary s;
  s.label = label;
  const auto t0 = std::chrono::steady_clock::now();
  // Seeds are independent and each is deterministic: run them on every core
  // (PRISMBOT_EVAL_THREADS caps it), results in seed order.
  s.runs.resize(seeds.size());
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  if (const char* cap = std::getenv("PRISMBOT_EVAL_THREADS")) {
    threads = static_cast<unsigned>(std::max(1, std::atoi(cap)));
  }
  threads = std::min<unsigned>(threads, static_cast<unsigned>(seeds.size()));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < seeds.size(); i = next++) {
      s.runs[i] = runEpisode(spec, path, seeds[i]);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  s.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summariseRuns(s, spec.planner_time.describe());
  return s;
}

void summariseRuns(BatchSummary& s, const std::string& time_charged) {
  s.mean_rms_cross_track = s.mean_rms_heading = s.mean_speed = s.mean_laps = 0.0;
  s.sim_time = s.mean_rms_true_cross_track = s.stopped_time = 0.0;
  s.completed = s.stops = s.occlusions = 0;
  const double n = static_cast<double>(s.runs.size());
  for (const EpisodeResult& r : s.runs) {
    s.mean_rms_cross_track += r.rms_cross_track / n;
    s.mean_rms_heading += r.rms_heading / n;
    s.mean_speed += r.mean_speed / n;
    s.mean_laps += r.laps / n;
    s.sim_time += r.sim_time;
    s.completed += r.completed ? 1 : 0;
    s.mean_rms_true_cross_track += r.rms_true_cross_track / n;
    s.stops += r.stops;
    s.occlusions += r.occlusions;
    s.stopped_time += r.stopped_time;
  }
  double var = 0.0;
  for (const EpisodeResult& r : s.runs) {
    var += std::pow(r.rms_cross_track - s.mean_rms_cross_track, 2) / std::max(1.0, n - 1.0);
  }
  s.sd_rms_cross_track = std::sqrt(var);
  summarisePlanner(s, time_charged);
}

void printTableHeader(std::ostream& out) {
  out << std::left << std::setw(28) << "run" << std::right << std::setw(8) << "seed"
      << std::setw(14) << "rms_cte_mm" << std::setw(16) << "rms_heading_rad" << std::setw(15)
      << "speed_mm_s" << std::setw(8) << "laps"
      << "\n";
}

void printSeedRows(std::ostream& out, const BatchSummary& s) {
  for (const EpisodeResult& r : s.runs) {
    out << std::left << std::setw(28) << s.label << std::right << std::setw(8) << r.seed
        << std::fixed << std::setprecision(2) << std::setw(14) << r.rms_cross_track * 1e3
        << std::setprecision(3) << std::setw(16) << r.rms_heading << std::setprecision(2)
        << std::setw(15) << r.mean_speed * 1e3 << std::setw(8) << r.laps
        << (r.completed ? "" : "  (not completed)") << "\n";
  }
}

void printSummaryRow(std::ostream& out, const BatchSummary& s) {
  out << std::left << std::setw(28) << s.label << std::right << std::setw(8) << "mean" << std::fixed
      << std::setprecision(2) << std::setw(14) << s.mean_rms_cross_track * 1e3
      << std::setprecision(3) << std::setw(16) << s.mean_rms_heading << std::setprecision(2)
      << std::setw(15) << s.mean_speed * 1e3 << std::setw(8) << s.mean_laps << "   (sd "
      << s.sd_rms_cross_track * 1e3 << " mm, " << s.completed << "/" << s.runs.size()
      << " completed)\n";
}

void printPlannerRow(std::ostream& out, const BatchSummary& s) {
  if (s.solves == 0) return;
  out << std::left << std::setw(28) << ""
      << "  planner: " << s.solves << " solves, median " << std::fixed << std::setprecision(3)
      << s.solve_time.median * 1e3 << " ms, p95 " << s.solve_time.p95 * 1e3 << " ms, max "
      << s.solve_time.max * 1e3 << " ms; " << s.overruns << " overruns (" << s.dropped
      << " poses never solved); time charged: " << s.planner_time << "\n";
  if (s.prepares == 0) return;
  out << std::left << std::setw(28) << ""
      << "  between decisions: " << s.prepares << " solves ahead, median " << std::fixed
      << std::setprecision(3) << s.prepare_time.median * 1e3 << " ms, p95 "
      << s.prepare_time.p95 * 1e3 << " ms, max " << s.prepare_time.max * 1e3 << " ms\n";
}

void printStopsRow(std::ostream& out, const BatchSummary& s) {
  out << std::left << std::setw(28) << ""
      << "  true pose: rms_cte " << std::fixed << std::setprecision(2)
      << s.mean_rms_true_cross_track * 1e3 << " mm; " << s.occlusions << " occlusions, " << s.stops
      << " stops, " << std::setprecision(1) << s.stopped_time << " s stopped (all runs)\n";
}

void printJson(std::ostream& out, const std::vector<BatchSummary>& batches) {
  using nlohmann::json;
  json runs = json::array();
  for (const BatchSummary& s : batches) {
    json per_seed = json::array();
    for (const EpisodeResult& r : s.runs) {
      json seed = {{"seed", r.seed},
                   {"rms_cross_track_m", r.rms_cross_track},
                   {"rms_heading_rad", r.rms_heading},
                   {"mean_cross_track_m", r.mean_cross_track},
                   {"mean_speed_mps", r.mean_speed},
                   {"laps", r.laps},
                   {"completed", r.completed},
                   {"sim_time_s", r.sim_time},
                   {"rms_true_cross_track_m", r.rms_true_cross_track},
                   {"stops", r.stops},
                   {"stopped_time_s", r.stopped_time},
                   {"occlusions", r.occlusions},
                   {"estimates_refused", r.estimates_refused}};
      if (r.calibration.steps > 0) {
        seed["calibration"] = {{"yaw_offset_rad", r.calibration.yaw_offset},
                               {"yaw_offset_sd_rad", r.calibration.yaw_offset_sd},
                               {"robot_time_s", r.calibration.robot_time}};
      }
      if (!r.session.empty()) {
        const SessionPoint& e = r.session.back();
        seed["session"] = {{"rotation_rad", e.rotation},
                           {"rotation_sd_rad", e.rotation_sd},
                           {"scale", e.scale},
                           {"curvature_per_m", e.curvature}};
      }
      per_seed.push_back(std::move(seed));
    }
    json run = {{"label", s.label},
                {"per_seed", std::move(per_seed)},
                {"mean",
                 {{"rms_cross_track_m", s.mean_rms_cross_track},
                  {"rms_heading_rad", s.mean_rms_heading},
                  {"mean_speed_mps", s.mean_speed},
                  {"laps", s.mean_laps},
                  {"sd_rms_cross_track_m", s.sd_rms_cross_track},
                  {"rms_true_cross_track_m", s.mean_rms_true_cross_track}}},
                {"completed", s.completed},
                {"stops", s.stops},
                {"stopped_time_s", s.stopped_time},
                {"occlusions", s.occlusions},
                {"sim_time_s", s.sim_time},
                {"wall_time_s", s.wall_time}};
    if (s.solves > 0) {
      run["planner"] = {{"time_charged", s.planner_time},
                        {"solves", s.solves},
                        {"overruns", s.overruns},
                        {"dropped", s.dropped},
                        {"solve_median_s", s.solve_time.median},
                        {"solve_p95_s", s.solve_time.p95},
                        {"solve_max_s", s.solve_time.max},
                        {"prepares", s.prepares},
                        {"prepare_median_s", s.prepare_time.median},
                        {"prepare_max_s", s.prepare_time.max}};
    }
    runs.push_back(std::move(run));
  }
  // A non-finite figure (a run that never moved) is null, not the invalid `nan`.
  out << json{{"runs", std::move(runs)}}.dump() << "\n";
}

}  // namespace eval
}  // namespace prismbot
