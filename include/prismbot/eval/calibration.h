// The rig calibration (planner/body_calibration.h) run on a simulated robot:
// the design's commands held one model step each, the poses at the steps'
// ends as motion capture reports them, the body's heading offset estimated.
#pragma once

#include <cstdint>

#include "prismbot/planner/body_calibration.h"
#include "prismbot/sim/plant_config.h"

namespace prismbot {
namespace eval {

planner::BodyCalibration calibrateOnPlant(const sim::PlantConfig& plant,
                                          const planner::MotionModel& model, std::uint64_t seed,
                                          const planner::CalibrationDesign& design = {});

}  // namespace eval
}  // namespace prismbot
