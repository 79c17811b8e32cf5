// Every run's trajectory as one CSV, for plots (prismbot_eval --trajectory):
//   kind,label,seed,t,x,y,yaw,cross_track,progress,command
// kind "path": the reference path's points (label, seed, t, yaw... empty);
// kind "pose": a run's pose every kTracePeriod s as the follower saw it
// (SI units: s, m, rad; world frame; cross_track signed, left +) and the
// last command sent by then (MotorPwm::toString: one PWM per motor).
#pragma once

#include <string>
#include <vector>

#include "prismbot/control/path.h"
#include "prismbot/eval/batch.h"

namespace prismbot {
namespace eval {

constexpr double kTracePeriod = 0.1;  // s between the poses kept of a run

// Every run's session estimates (prismbot_eval --session-trace), SI units:
//   label,seed,t,rotation,rotation_sd,scale,scale_sd,curvature,curvature_sd
// rotation: the rad the robot's steps are turned in the tracked frame against
// the model's (a rigid body off by +o shows as -o); curvature in rad/m.
void writeSessionTraces(const std::string& file, const std::vector<BatchSummary>& batches);

// Throws std::runtime_error naming the file when it cannot be written.
void writeTrajectories(const std::string& file, const control::Path& path,
                       const std::vector<BatchSummary>& batches);

}  // namespace eval
}  // namespace prismbot
