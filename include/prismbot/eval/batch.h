// Many episodes over seeds, and their summary: what prismbot_eval prints.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "prismbot/eval/episode.h"

namespace prismbot {
namespace eval {

// Median, 95th percentile and maximum of a sample (s), and its size; zeros when empty.
struct Percentiles {
  double median = 0, p95 = 0, max = 0;
  std::size_t count = 0;
};
Percentiles percentiles(std::vector<double> seconds);

struct BatchSummary {
  std::string label;
  std::vector<EpisodeResult> runs;
  double mean_rms_cross_track = 0.0;
  double sd_rms_cross_track = 0.0;
  double mean_rms_heading = 0.0;
  double mean_speed = 0.0;
  double mean_laps = 0.0;
  double sim_time = 0.0;   // s, summed
  double wall_time = 0.0;  // s
  int completed = 0;
  double mean_rms_true_cross_track = 0.0;  // m
  int stops = 0, occlusions = 0;           // summed over the runs
  double stopped_time = 0.0;               // s, summed
  // The planner's solves over every run (none for a strategy answered in the pose callback).
  std::string planner_time;  // how its time was charged
  unsigned long solves = 0, overruns = 0, dropped = 0;
  Percentiles solve_time;  // s, measured wall time
  // The planner's work between decisions (the MDP's solves ahead, replan_period).
  unsigned long prepares = 0;
  Percentiles prepare_time;  // s, measured wall time
};

BatchSummary runBatch(const EpisodeSpec& spec, const control::Path& path,
                      const std::vector<std::uint64_t>& seeds, const std::string& label);

// Every figure of s from its runs (runBatch does this; so does a plant
// family's mean of members, from all its members' runs): the means over the
// runs, the sums, the spread of the RMS cross-track and the planner's
// figures. The wall time is left as it is.
void summariseRuns(BatchSummary& s, const std::string& time_charged);

// The planner's figures of s from its runs' solves (summariseRuns does this).
void summarisePlanner(BatchSummary& s, const std::string& time_charged);

void printTableHeader(std::ostream& out);
void printSeedRows(std::ostream& out, const BatchSummary& s);
void printSummaryRow(std::ostream& out, const BatchSummary& s);
// The planner's line under a summary row (nothing without a planner).
void printPlannerRow(std::ostream& out, const BatchSummary& s);
// The true pose's error, the stale rule's stops and the occlusions under a
// summary row (prismbot_eval prints it with --occlusion or --pose-source).
void printStopsRow(std::ostream& out, const BatchSummary& s);
void printJson(std::ostream& out, const std::vector<BatchSummary>& batches);

}  // namespace eval
}  // namespace prismbot
