// Contacts between simulated robots: each robot is a disc of its footprint
// radius. The monitor is told every robot's position at a time and reports
// each contact as it begins (two discs that overlap and did not before), the
// closest approach of every pair, and how long pairs spent in contact.
// pushApart is the contact itself: discs that overlap are pushed apart, each
// by half the overlap along the line between their centres. A vibrating robot
// has next to no momentum and its feet grip the floor (the thesis' robot
// stops within a step when its motors do), so a push moves the pushed robot
// just out of the way and no further: a position correction, not an impulse.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace prismbot {
namespace sim {

// m two discs in contact must part by before their contact ends.
constexpr double kParted = 1e-3;

struct Contact {
  std::size_t a = 0, b = 0;  // robot indices, a < b
  double t = 0.0;            // s, when the discs first overlapped
  double distance = 0.0;     // m between the centres then
};

struct PairApproach {
  std::size_t a = 0, b = 0;
  double distance = 0.0;   // m, the smallest centre distance seen
  double t = 0.0;          // s, when
  double clearance = 0.0;  // m, distance minus both radii (negative: in contact)
};

// The displacement (m, world) of each disc that takes every overlapping pair
// apart (one pass over the pairs; a pair pushed by a third is taken apart at
// the next call).
std::vector<Eigen::Vector2d> pushApart(const std::vector<Eigen::Vector2d>& positions,
                                       const std::vector<double>& radii);

class ContactMonitor {
 public:
  explicit ContactMonitor(std::vector<double> radii);  // m, one per robot
  // The robots' positions (m, world) at time t (s); returns the contacts that began.
  std::vector<Contact> update(double t, const std::vector<Eigen::Vector2d>& positions);
  const std::vector<Contact>& contacts() const { return contacts_; }
  // Every pair's closest approach (a < b, in order), after at least one update.
  const std::vector<PairApproach>& approaches() const { return approaches_; }
  // The pair whose clearance was smallest.
  PairApproach closest() const;
  double contactSeconds() const { return contact_seconds_; }  // summed over pairs

 private:
  std::vector<double> radii_;
  std::vector<PairApproach> approaches_;
  std::vector<char> touching_;
  std::vector<Contact> contacts_;
  double last_t_ = 0.0, contact_seconds_ = 0.0;
  bool started_ = false;
};

}  // namespace sim
}  // namespace prismbot
