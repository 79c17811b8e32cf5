#include "prismbot/mocap/rig_frames.h"

#include <cstdio>
#include <sstream>

namespace prismbot {
namespace mocap {

RigMessage parseRigMessage(const std::string& text) {
  std::istringstream in(text);
  std::string kind;
  RigMessage m;
  if (!(in >> kind)) return m;
  if (kind == "occlude") {
    int on = 0;
    if (in >> m.body >> on) m.kind = RigMessage::Kind::Occlude, m.occluded = on != 0;
  } else if (kind == "frame" && in >> m.age) {
    m.kind = RigMessage::Kind::Frame;
    for (RigBodyPose p; in >> p.body >> p.x >> p.y >> p.yaw;) m.poses.push_back(p);
  }
  return m;
}

std::string formatRigFrame(double age, const std::vector<RigBodyPose>& poses) {
  char b[96];
  std::snprintf(b, sizeof b, "frame %.6f", age);
  std::string out = b;
  for (const RigBodyPose& p : poses) {
    std::snprintf(b, sizeof b, " %zu %.6f %.6f %.6f", p.body, p.x, p.y, p.yaw);
    out += b;
  }
  return out;
}

}  // namespace mocap
}  // namespace prismbot
