// The MdpStrategy's decision side: reading a solve's values at the robot
// (the instant action, from the value's slope there) and the plan it predicts.
#include <algorithm>
#include <cmath>

#include "prismbot/control/mdp_strategy.h"

namespace prismbot {
namespace control {

int MdpStrategy::instantAction(const Solution& s, int x, int y, int h) const {
  // The robot at a cell centre with its heading a bin's centre.
  return bestAction(s, slopeAt(s, x, y, h), params_.grid.headingOf(h));
}

MdpStrategy::FramePose MdpStrategy::inFrame(const Frame& frame, const Pose2D& pose) const {
  const planner::GridSpec& g = params_.grid;
  const double dx = pose.x - frame.ox, dy = pose.y - frame.oy;
  FramePose f;
  f.x = (frame.c * dx + frame.s * dy) / g.cell;
  f.y = (-frame.s * dx + frame.c * dy) / g.cell;
  f.heading = wrapAngle(pose.yaw - frame.rot);
  // Bin ih's centre at ih, unwrapped to lie within half a turn of the solve's bin.
  double dh = (f.heading + M_PI) / g.headingBin() - 0.5 - frame.h;
  dh -= g.nh * std::round(dh / g.nh);
  f.h = frame.h + dh;
  return f;
}

double MdpStrategy::frameDistance(const Frame& frame, const FramePose& f) const {
  return std::max({std::abs(f.x - frame.x), std::abs(f.y - frame.y), std::abs(f.h - frame.h)});
}

int MdpStrategy::reusedAction(const Pose2D& pose) const {
  const Solution& s = *front_;
  const planner::GridSpec& g = params_.grid;
  const FramePose f = inFrame(s.frame, pose);
  if (frameDistance(s.frame, f) > params_.replan_cells) return -1;
  // The cell below the pose on an axis of n cells and its fraction of the
  // way to the next. Up to half a cell outside the window it is the edge
  // cell's (a fresh solve would place the robot on that cell: the lookahead
  // puts it at the window's back edge, and a robot standing there drifts out
  // by a hair); further out, none.
  auto below = [](double v, int n, int& i0, double& frac) {
    if (v < -0.5 || v > n - 0.5) return false;
    v = std::clamp(v, 0.0, n - 1.0);
    i0 = std::min(static_cast<int>(std::floor(v)), n - 2);
    frac = v - i0;
    return true;
  };
  int x0 = 0, y0 = 0;
  double tx = 0, ty = 0;
  if (!below(f.x, g.nx, x0, tx) || !below(f.y, g.ny, y0, ty)) return -1;  // off the window
  const int h0 = static_cast<int>(std::floor(f.h));
  const double th = f.h - h0;
  // The value's slope at the pose: the slopes at the eight cells around it,
  // blended trilinearly (the solve's values hold there: solveFrom's
  // margin); each action's step turned by the robot's own heading.
  ValueSlope d;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 2; ++k) {
        const double w = (i ? tx : 1 - tx) * (j ? ty : 1 - ty) * (k ? th : 1 - th);
        if (w <= 0) continue;
        const ValueSlope c = slopeAt(s, x0 + i, y0 + j, ((h0 + k) % g.nh + g.nh) % g.nh);
        d.gx += w * c.gx, d.gy += w * c.gy, d.gh += w * c.gh;
        d.hxx += w * c.hxx, d.hyy += w * c.hyy, d.hhh += w * c.hhh, d.hxy += w * c.hxy;
      }
    }
  }
  return bestAction(s, d, f.heading);
}

MdpStrategy::ValueSlope MdpStrategy::slopeAt(const Solution& s, int x, int y, int h) const {
  const planner::GridSpec& g = params_.grid;
  const std::vector<float>& v = s.solver->value();
  // Offsets to the neighbours on each axis: one each side, or only the one
  // inside where the window ends (headings wrap).
  const int x0 = x > 0 ? -1 : 0, x1 = x < g.nx - 1 ? 1 : 0;
  const int y0 = y > 0 ? -1 : 0, y1 = y < g.ny - 1 ? 1 : 0;
  auto at = [&](int dx, int dy, int dh) {
    const int ih = ((h + dh) % g.nh + g.nh) % g.nh;
    return static_cast<double>(v[static_cast<std::size_t>(g.index(x + dx, y + dy, ih))]);
  };
  const double c = at(0, 0, 0);
  ValueSlope d;
  d.gx = (at(x1, 0, 0) - at(x0, 0, 0)) / std::max(1, x1 - x0);
  d.gy = (at(0, y1, 0) - at(0, y0, 0)) / std::max(1, y1 - y0);
  d.gh = 0.5 * (at(0, 0, 1) - at(0, 0, -1));
  d.hxx = x1 - x0 == 2 ? at(1, 0, 0) - 2 * c + at(-1, 0, 0) : 0.0;
  d.hyy = y1 - y0 == 2 ? at(0, 1, 0) - 2 * c + at(0, -1, 0) : 0.0;
  d.hhh = at(0, 0, 1) - 2 * c + at(0, 0, -1);
  d.hxy = (at(x1, y1, 0) - at(x1, y0, 0) - at(x0, y1, 0) + at(x0, y0, 0)) /
          (std::max(1, x1 - x0) * std::max(1, y1 - y0));
  return d;
}

int MdpStrategy::bestAction(const Solution& s, const ValueSlope& d, double heading) const {
  const planner::GridSpec& g = params_.grid;
  const std::vector<planner::StepGaussian>& steps = s.steps->steps;
  const double hc = std::cos(heading), hs = std::sin(heading);
  std::vector<double>& scores = scores_;
  scores.resize(steps.size());
  for (std::size_t a = 0; a < steps.size(); ++a) {
    const Eigen::Vector3d& m = steps[a].mean;
    const Eigen::Vector3d& sd = steps[a].stddev;
    const double u = (hc * m.x() - hs * m.y()) / g.cell, w = (hs * m.x() + hc * m.y()) / g.cell;
    const double turn = m.z() / g.headingBin();
    // The step's spread in the planning frame (cells^2, bins^2).
    const double sx2 = sd.x() * sd.x() / (g.cell * g.cell),
                 sy2 = sd.y() * sd.y() / (g.cell * g.cell);
    const double suu = hc * hc * sx2 + hs * hs * sy2, sww = hs * hs * sx2 + hc * hc * sy2;
    const double suw = hc * hs * (sx2 - sy2);
    const double sh2 = sd.z() * sd.z() / (g.headingBin() * g.headingBin());
    scores[a] = s.problem.action_cost[a] + d.gx * u + d.gy * w + d.gh * turn +
                0.5 * (d.hxx * suu + 2 * d.hxy * suw + d.hyy * sww + d.hhh * sh2);
  }
  return static_cast<int>(std::min_element(scores.begin(), scores.end()) - scores.begin());
}

MotorPwm MdpStrategy::finishDecision(double t, const Pose2D& pose, int action) {
  const bool stationary = params_.solver == "policy_iteration";
  // The predicted mean path, for rviz: the stage policies along the mean
  // steps, read in the last solve's frame.
  const Solution& s = *front_;
  const planner::GridSpec& g = params_.grid;
  auto stateOf = [&](const Pose2D& q) {
    const FramePose f = inFrame(s.frame, q);
    const int ix = std::clamp(static_cast<int>(std::lround(f.x)), 0, g.nx - 1);
    const int iy = std::clamp(static_cast<int>(std::lround(f.y)), 0, g.ny - 1);
    return g.index(ix, iy, g.binOf(f.heading));
  };
  plan_.assign(1, pose);
  for (int k = 0; k < params_.horizon; ++k) {
    const Pose2D& q = plan_.back();
    const int a = k == 0 ? action : s.solver->action(stationary ? 0 : k, stateOf(q));
    const Eigen::Vector3d& d = s.steps->steps[static_cast<std::size_t>(a)].mean;
    plan_.push_back(afterStep(q, d.x(), d.y(), d.z()));
  }
  last_decision_t_ = t;
  last_pose_ = pose;
  last_action_ = action;
  return params_.actions[static_cast<std::size_t>(action)];
}

}  // namespace control
}  // namespace prismbot
