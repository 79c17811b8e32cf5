#include "prismbot/sim/contacts.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace prismbot {
namespace sim {

std::vector<Eigen::Vector2d> pushApart(const std::vector<Eigen::Vector2d>& positions,
                                       const std::vector<double>& radii) {
  if (positions.size() != radii.size()) {
    throw std::invalid_argument("contacts: " + std::to_string(positions.size()) +
                                " positions for " + std::to_string(radii.size()) + " robots");
  }
  std::vector<Eigen::Vector2d> moved(positions.size(), Eigen::Vector2d::Zero());
  for (std::size_t a = 0; a < positions.size(); ++a) {
    for (std::size_t b = a + 1; b < positions.size(); ++b) {
      const Eigen::Vector2d d = positions[b] - positions[a];
      const double reach = radii[a] + radii[b];
      const double dist = d.norm();
      if (dist >= reach) continue;
      // Centres on top of each other: apart along x (any line would do).
      const Eigen::Vector2d u = dist > 1e-12 ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1, 0);
      const double half = 0.5 * (reach - dist);
      moved[a] -= half * u;
      moved[b] += half * u;
    }
  }
  return moved;
}

ContactMonitor::ContactMonitor(std::vector<double> radii) : radii_(std::move(radii)) {
  const std::size_t n = radii_.size();
  for (std::size_t a = 0; a < n; ++a) {
    if (!(radii_[a] > 0)) {
      throw std::invalid_argument("robot " + std::to_string(a) + ": footprint radius " +
                                  std::to_string(radii_[a]) + " m must be positive");
    }
    for (std::size_t b = a + 1; b < n; ++b) {
      approaches_.push_back(PairApproach{a, b, std::numeric_limits<double>::infinity(), 0.0,
                                         std::numeric_limits<double>::infinity()});
    }
  }
  touching_.assign(approaches_.size(), 0);
}

std::vector<Contact> ContactMonitor::update(double t,
                                            const std::vector<Eigen::Vector2d>& positions) {
  if (positions.size() != radii_.size()) {
    throw std::invalid_argument("contacts: " + std::to_string(positions.size()) +
                                " positions for " + std::to_string(radii_.size()) + " robots");
  }
  const double dt = started_ ? t - last_t_ : 0.0;
  started_ = true;
  last_t_ = t;
  std::vector<Contact> began;
  for (std::size_t k = 0; k < approaches_.size(); ++k) {
    PairApproach& p = approaches_[k];
    const double d = (positions[p.a] - positions[p.b]).norm();
    const double reach = radii_[p.a] + radii_[p.b];
    if (d < p.distance) {
      p.distance = d;
      p.t = t;
      p.clearance = d - reach;
    }
    // A contact begins when the discs overlap and lasts until they part by
    // more than kParted: pushed apart (pushApart) to exactly touching, a pair
    // at rest is one contact, not one a check.
    const bool touching = d < reach || (touching_[k] && d < reach + kParted);
    if (touching && touching_[k]) contact_seconds_ += dt;
    if (touching && !touching_[k]) began.push_back(Contact{p.a, p.b, t, d});
    touching_[k] = touching;
  }
  contacts_.insert(contacts_.end(), began.begin(), began.end());
  return began;
}

PairApproach ContactMonitor::closest() const {
  PairApproach best;
  best.clearance = std::numeric_limits<double>::infinity();
  best.distance = std::numeric_limits<double>::infinity();
  for (const PairApproach& p : approaches_)
    if (p.clearance < best.clearance) best = p;
  return best;
}

}  // namespace sim
}  // namespace prismbot
