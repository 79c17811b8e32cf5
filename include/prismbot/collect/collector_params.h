// The collector nodelet's parameters (prismbot/Collector): the structs'
// initialisers are the defaults, the table names them for rosparam, and
// config/collector.yaml documents them (checked against the table by a test).
#pragma once

#include "prismbot/collect/excitation_schedule.h"
#include "prismbot/common/param_table.h"

namespace prismbot {
namespace collect {

struct CollectorParams {
  ExcitationParams excitation;  // its motors come from the robot file
  std::string robot;  // the robot file ("": the thesis robot, config/robots/prism_thesis.yaml)
  std::string commands_file;       // a design's commands instead of the levels' grid ("": the grid)
  double stale_timeout = 0.2;      // s without a fresh pose before the motors stop
  bool shutdown_when_done = true;  // exit (and so end a launch) when the schedule is complete
  int min_subscribers = 1;         // on `excitation` (the recorder) before the schedule starts
};

const ParamTable& collectorParamTable();

}  // namespace collect
}  // namespace prismbot
