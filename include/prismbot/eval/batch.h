// Many episodes over seeds, and their summary: what prismbot_eval prints.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "prismbot/eval/episode.h"

namespace prismbot {
namespace eval {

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
};

BatchSummary runBatch(const EpisodeSpec& spec, const control::Path& path,
                      const std::vector<std::uint64_t>& seeds, const std::string& label);

void printTableHeader(std::ostream& out);
void printSeedRows(std::ostream& out, const BatchSummary& s);
void printSummaryRow(std::ostream& out, const BatchSummary& s);
void printJson(std::ostream& out, const std::vector<BatchSummary>& batches);

}  // namespace eval
}  // namespace prismbot
