#include "prismbot/control/path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "prismbot/common/yaml_fields.h"

namespace prismbot {
namespace control {
namespace {

std::vector<Eigen::Vector2d> resample(const std::vector<Eigen::Vector2d>& in, bool closed,
                                      double spacing) {
  std::vector<Eigen::Vector2d> pts = in;
  if (closed) pts.push_back(in.front());
  std::vector<double> s(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) s[i] = s[i - 1] + (pts[i] - pts[i - 1]).norm();
  const double total = s.back();
  if (!(total > 0.0)) throw std::invalid_argument("path has zero length");
  const std::size_t n =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::round(total / spacing)));
  std::vector<Eigen::Vector2d> out;
  // Closed: n points, the segment from the last back to the first closes it.
  const std::size_t count = closed ? n : n + 1;
  out.reserve(count);
  std::size_t j = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(n);
    while (j + 2 < pts.size() && s[j + 1] < target) ++j;
    const double seg = s[j + 1] - s[j];
    const double f = seg > 0.0 ? std::clamp((target - s[j]) / seg, 0.0, 1.0) : 0.0;
    out.push_back(pts[j] + f * (pts[j + 1] - pts[j]));
  }
  return out;
}

}  // namespace

Path::Path(const std::vector<Eigen::Vector2d>& points, bool closed, double spacing)
    : spacing_(spacing), closed_(closed) {
  if (!(spacing > 0.0)) throw std::invalid_argument("path spacing must be positive");
  std::vector<Eigen::Vector2d> distinct;
  for (const auto& p : points) {
    if (!p.allFinite()) throw std::invalid_argument("path has a non-finite point");
    if (distinct.empty() || (p - distinct.back()).norm() > 1e-9) distinct.push_back(p);
  }
  if (closed && distinct.size() > 1 && (distinct.front() - distinct.back()).norm() < 1e-9) {
    distinct.pop_back();
  }
  if (distinct.size() < 2) throw std::invalid_argument("path needs at least two distinct points");
  points_ = resample(distinct, closed, spacing);
  s_.resize(points_.size());
  s_[0] = 0.0;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
  }
  length_ = closed_ ? s_.back() + (points_.front() - points_.back()).norm() : s_.back();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const std::size_t a = closed_ || i + 1 < points_.size() ? i : i - 1;
    const Eigen::Vector2d d = points_[(a + 1) % points_.size()] - points_[a];
    segment_heading_.push_back(std::atan2(d.y(), d.x()));
  }
}

Path Path::shifted(const Eigen::Vector2d& by) const {
  std::vector<Eigen::Vector2d> moved = points_;
  for (Eigen::Vector2d& q : moved) q += by;
  return Path(moved, closed_, spacing_);
}

Path Path::figureEight(double a, double b, double spacing) {
  if (!(a > 0.0) || !(b > 0.0)) throw std::invalid_argument("figure-8 size must be positive");
  const int n = 20000;  // dense enough that resampling error is far below a micrometre
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * M_PI * i / n;
    pts.emplace_back(a * std::cos(t), b * std::sin(t) * std::cos(t));
  }
  return Path(pts, true, spacing);
}

bool PathFileInfo::looksClosed(bool closed, double spacing) const {
  return !closed && !closed_decided && end_gap <= std::max(4.0 * spacing, longest_side + 1e-9);
}

std::string Path::summary() const {
  char b[64];
  std::snprintf(b, sizeof b, "%s, %.3f m", closed_ ? "closed" : "open", length_);
  return b;
}

std::string Path::describeLoaded(const std::string& file, const Path& path,
                                 const PathFileInfo& info) {
  std::string out = file + ": " + path.summary();
  if (info.looksClosed(path.closed(), path.spacing())) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "; WARNING: its ends are %.3f m apart, no farther than its own points: if it "
                  "is a closed path, repeat the first point at the end, or say so (YAML "
                  "closed: true, path_closed: true, --closed)",
                  info.end_gap);
    out += b;
  }
  return out;
}

Path Path::loadFile(const std::string& file, double spacing, std::optional<bool> closed_given,
                    PathFileInfo* info) {
  const bool yaml = file.size() > 5 && (file.rfind(".yaml") == file.size() - 5 ||
                                        file.rfind(".yml") == file.size() - 4);
  std::vector<Eigen::Vector2d> pts;
  bool closed = false;
  if (yaml) {
    const YamlField root = YamlField::loadFile(file);
    closed = root.getBool("closed", false);
    if (root.has("closed") && info) info->closed_decided = true;
    const YamlField list = root["points"];
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::vector<double> xy = list.at(i).asDoubles();
      if (xy.size() != 2) list.at(i).fail("expected [x, y]");
      pts.emplace_back(xy[0], xy[1]);
    }
    root.rejectUnknownKeys();
  } else {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": cannot open the path file");
    std::string line;
    int number = 0;
    bool first = true;  // the first line that is not a comment may be a header
    while (std::getline(in, line)) {
      ++number;
      if (line.empty() || line[0] == '#') continue;
      const bool header_allowed = first;
      first = false;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream fields(line);
      double x = 0.0, y = 0.0;
      if (!(fields >> x >> y) || !std::isfinite(x) || !std::isfinite(y)) {
        if (header_allowed) continue;  // a header such as "x,y"
        throw std::runtime_error(file + ":" + std::to_string(number) +
                                 ": expected two numbers x, y in metres");
      }
      pts.emplace_back(x, y);
    }
    // A CSV path is closed when it ends where it began.
    closed = pts.size() > 2 && (pts.front() - pts.back()).norm() < 1e-6;
  }
  if (closed_given) closed = *closed_given;
  if (info) {
    if (closed_given) info->closed_decided = true;
    if (!pts.empty()) info->end_gap = (pts.front() - pts.back()).norm();
    for (std::size_t i = 1; i < pts.size(); ++i) {
      info->longest_side = std::max(info->longest_side, (pts[i] - pts[i - 1]).norm());
    }
  }
  try {
    return Path(pts, closed, spacing);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
}

double Path::wrapS(double s) const {
  if (!closed_) return std::clamp(s, 0.0, length_);
  double w = std::fmod(s, length_);
  return w < 0.0 ? w + length_ : w;
}

Eigen::Vector2d Path::pointAt(double s) const {
  s = wrapS(s);
  std::size_t i = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  i = i == 0 ? 0 : i - 1;
  const std::size_t j = (i + 1) % points_.size();
  if (!closed_ && i + 1 >= points_.size()) return points_.back();
  const double seg = (points_[j] - points_[i]).norm();
  const double f = seg > 0.0 ? (s - s_[i]) / seg : 0.0;
  return points_[i] + std::clamp(f, 0.0, 1.0) * (points_[j] - points_[i]);
}

double Path::headingAt(double s) const {
  const double h = 0.5 * spacing_;
  const Eigen::Vector2d d = pointAt(closed_ ? s + h : std::min(s + h, length_)) -
                            pointAt(closed_ ? s - h : std::max(s - h, 0.0));
  return std::atan2(d.y(), d.x());
}

double Path::curvatureAt(double s) const {
  const double h = 4.0 * spacing_;
  const double a = headingAt(s - h), b = headingAt(s + h);
  double d = b - a;
  d = std::remainder(d, 2.0 * M_PI);
  return d / (2.0 * h);
}

PathProjection Path::projectOnSegment(const Eigen::Vector2d& p, std::size_t i) const {
  const std::size_t j = (i + 1) % points_.size();
  const Eigen::Vector2d a = points_[i], d = points_[j] - a;
  const double len2 = d.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  PathProjection r;
  r.point = a + f * d;
  const double seg = std::sqrt(len2);
  r.s = wrapS(s_[i] + f * seg);
  r.heading = segment_heading_[i];
  const Eigen::Vector2d e = p - r.point;
  r.distance = e.norm();
  const double cross = d.x() * e.y() - d.y() * e.x();
  r.signed_distance = cross >= 0.0 ? r.distance : -r.distance;
  return r;
}

PathProjection Path::nearest(const Eigen::Vector2d& p) const {
  PathProjection best;
  best.distance = INFINITY;
  for (std::size_t i = 0; i < segmentCount(); ++i) {
    // Cheap reject: a segment whose start is farther than best + spacing cannot win.
    if ((points_[i] - p).squaredNorm() >
        (best.distance + 2.0 * spacing_) * (best.distance + 2.0 * spacing_)) {
      continue;
    }
    const PathProjection r = projectOnSegment(p, i);
    if (r.distance < best.distance) best = r;
  }
  return best;
}

void Path::distanceAndHeadingInRange(const Eigen::Vector2d& p, double s_from, double s_to,
                                     double& distance, double& heading, double& s) const {
  const long n = static_cast<long>(segmentCount());
  long first = static_cast<long>(std::floor(s_from / spacing_)) - 1;
  long last = static_cast<long>(std::ceil(s_to / spacing_)) + 1;
  if (s_to - s_from >= length_) first = 0, last = n - 1;
  auto index = [&](long k) { return closed_ ? ((k % n) + n) % n : std::clamp(k, 0L, n - 1); };
  auto squaredDistance = [&](long i, double& f) {
    const std::size_t a = static_cast<std::size_t>(i);
    const std::size_t b = (a + 1) % points_.size();
    const double ax = points_[a].x(), ay = points_[a].y();
    const double dx = points_[b].x() - ax, dy = points_[b].y() - ay;
    const double len2 = dx * dx + dy * dy;
    const double ex = p.x() - ax, ey = p.y() - ay;
    f = len2 > 0.0 ? std::clamp((ex * dx + ey * dy) / len2, 0.0, 1.0) : 0.0;
    const double rx = ex - f * dx, ry = ey - f * dy;
    return rx * rx + ry * ry;
  };
  // Coarse to fine: the nearest of every kStride-th point, then every segment
  // around it. Far from a curve, where many of its parts are nearly
  // equidistant, the coarse pass may settle on a neighbour of the true nearest
  // part (test_path: exact within 3 cm of the figure-8, within 2 % at 12 cm);
  // the planner's decisions are made near the path.
  constexpr long kStride = 4;
  double best = INFINITY, f = 0.0, best_f = 0.0;
  long best_k = first;
  // The index walks with k, wrapping (closed) or held at the ends (open),
  // without a division per point: the planner asks this once per grid cell.
  long i = index(first);
  for (long k = first; k <= last; k += kStride) {
    const Eigen::Vector2d& q = points_[static_cast<std::size_t>(i)];
    const double d2 = (q - p).squaredNorm();
    if (d2 < best) best = d2, best_k = k;
    if (closed_) {
      i += kStride;
      if (i >= n) i -= n * (i / n);
    } else {
      i = std::clamp(k + kStride, 0L, n - 1);
    }
  }
  best = INFINITY;
  long best_i = index(best_k);
  for (long k = std::max(first, best_k - kStride); k <= std::min(last, best_k + kStride); ++k) {
    const long i = index(k);
    const double d2 = squaredDistance(i, f);
    if (d2 < best) best = d2, best_i = i, best_f = f;
  }
  heading = segment_heading_[static_cast<std::size_t>(best_i)];
  const std::size_t a = static_cast<std::size_t>(best_i);
  const Eigen::Vector2d d = points_[(a + 1) % points_.size()] - points_[a];
  const Eigen::Vector2d e = p - points_[a];
  distance = d.x() * e.y() - d.y() * e.x() >= 0.0 ? std::sqrt(best) : -std::sqrt(best);
  s = wrapS(s_[a] + best_f * d.norm());
}

PathProjection Path::nearestInRange(const Eigen::Vector2d& p, double s_from, double s_to) const {
  if (s_to - s_from >= length_) return nearest(p);
  const std::size_t n = segmentCount();
  const long first = static_cast<long>(std::floor(s_from / spacing_)) - 1;
  const long last = static_cast<long>(std::ceil(s_to / spacing_)) + 1;
  PathProjection best;
  best.distance = INFINITY;
  for (long k = first; k <= last; ++k) {
    long i = k;
    if (closed_) {
      i = ((k % static_cast<long>(n)) + static_cast<long>(n)) % static_cast<long>(n);
    } else if (k < 0 || k >= static_cast<long>(n)) {
      continue;
    }
    const PathProjection r = projectOnSegment(p, static_cast<std::size_t>(i));
    if (r.distance < best.distance) best = r;
  }
  return best;
}

}  // namespace control
}  // namespace prismbot
