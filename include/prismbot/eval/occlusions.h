// Occlusions of the robot's markers at random times (a hand, a cable, another
// robot): windows of plant time in which the motion capture reports nothing
// while the robot moves on. One window of `duration` s in each `interval` s,
// at a random place in it, so a run sees about one every `interval` s.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace prismbot {
namespace eval {

struct OcclusionSpec {
  double duration = 0.0;  // s of each occlusion; 0: none
  double interval = 5.0;  // s: one occlusion in each such stretch of the run
};

// Throws std::invalid_argument naming the field: duration < 0, or an
// interval that does not leave 0.5 s of tracking around each occlusion.
void validate(const OcclusionSpec& o);

// [start, end) windows, s, ending before `until`; deterministic for a seed.
std::vector<std::pair<double, double>> occlusionWindows(const OcclusionSpec& o, double until,
                                                        std::uint64_t seed);

}  // namespace eval
}  // namespace prismbot
