#include "prismbot/eval/trajectory.h"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace prismbot {
namespace eval {

void writeSessionTraces(const std::string& file, const std::vector<BatchSummary>& batches) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("--session-trace: cannot write " + file);
  out << "label,seed,t,rotation,rotation_sd,scale,scale_sd,curvature,curvature_sd\n"
      << std::setprecision(7);
  for (const BatchSummary& b : batches) {
    for (const EpisodeResult& r : b.runs) {
      for (const SessionPoint& p : r.session) {
        out << b.label << "," << r.seed << "," << p.t << "," << p.rotation << "," << p.rotation_sd
            << "," << p.scale << "," << p.scale_sd << "," << p.curvature << "," << p.curvature_sd
            << "\n";
      }
    }
  }
  if (!out.flush()) throw std::runtime_error("--session-trace: cannot write " + file);
}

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
