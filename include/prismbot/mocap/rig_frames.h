// The simulated rig's messages to its Motive (prismbot.rig:
// prismbot_rig_plant sends the frames, Rig.occlude in src/prismbot/rig/rig.py
// the occlusions; natnet_test_server and vrpn_test_server --poses-port read
// them), one UDP datagram each, text:
//   "frame AGE K X Y YAW [K X Y YAW ...]"  a motion-capture frame: exposed AGE s
//       before it was sent; body K (the index of --bodies / --trackers) at
//       X, Y (m) and YAW (rad), world Z-up; a body not listed was not seen
//   "occlude K 1" (or 0)  Motive loses (finds again) body K's markers
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace prismbot {
namespace mocap {

struct RigBodyPose {
  std::size_t body = 0;
  double x = 0, y = 0, yaw = 0;
};

struct RigMessage {
  enum class Kind { Frame, Occlude, Unknown } kind = Kind::Unknown;
  double age = 0;                  // Frame: s since its exposure
  std::vector<RigBodyPose> poses;  // Frame
  std::size_t body = 0;            // Occlude
  bool occluded = false;           // Occlude
};

// Unknown for anything else (or a frame without its age).
RigMessage parseRigMessage(const std::string& text);
std::string formatRigFrame(double age, const std::vector<RigBodyPose>& poses);

}  // namespace mocap
}  // namespace prismbot
