#include "prismbot/eval/trajectory.h"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace prismbot {
namespace eval {

void writeTrajectories(const std::string& file, const control::Path& path,
                       const std::vector<BatchSummary>& batches) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("--trajectory: cannot write " + file);
  out << "kind,label,seed,t,x,y,yaw,cross_track,progress,command\n" << std::setprecision(7);
  const double spacing = 0.005;  // m between the path's points
  for (double s = 0; s <= path.length(); s += spacing) {
    const Eigen::Vector2d p = path.pointAt(s);
    out << "path,,,," << p.x() << "," << p.y() << ",,,,\n";
  }
  for (const BatchSummary& b : batches) {
    for (const EpisodeResult& r : b.runs) {
      for (const TracePoint& q : r.trace) {
        out << "pose," << b.label << "," << r.seed << "," << q.t << "," << q.x << "," << q.y << ","
            << q.yaw << "," << q.cross_track << "," << q.progress << "," << q.command.toString()
            << "\n";
      }
    }
  }
  if (!out.flush()) throw std::runtime_error("--trajectory: cannot write " + file);
}

}  // namespace eval
}  // namespace prismbot
