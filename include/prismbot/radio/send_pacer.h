// When the radio sends the next packet to a robot: on a steady grid of
// 1/rate (the latest command repeated), and a changed command at once while
// a credit for changes holds one send. A change that comes between the
// grid's sends then reaches the motors without waiting up to a period (at
// 100 Hz, 0-10 ms, which a collection's steps would carry of the command
// before them), and the grid restarts from it. The credit refills at a
// quarter of the rate up to two sends, so changes rarer than that (a
// collector's steps, a controller at the grid's pace or slower most of the
// time) all go at once, and a stream of changes sends at most 1.25 times the
// rate on average: a fleet's share of a dongle holds but for that margin
// (at most 2 + 1.25 * rate * T sends in any T seconds).
#pragma once

#include "prismbot/radio/shared_dongle.h"

namespace prismbot {
namespace radio {

class SendPacer {
 public:
  SendPacer(double rate_hz, SteadyClock::time_point start);

  // The next send: the grid's next point, or for a changed command (one not
  // yet sent) as soon as the credit holds one send, if that is sooner.
  SteadyClock::time_point due(bool changed) const;
  // A send began at `at`. One on the grid keeps the grid; one before it (a
  // change's) spends a send of credit and restarts the grid from it.
  void sent(SteadyClock::time_point at);
  // After a send: true when it ended past the grid's next point (a late
  // tick), and the grid restarts from `now` rather than bursting to catch up.
  bool late(SteadyClock::time_point now);

 private:
  static constexpr double kBurst = 2.0;    // sends of credit at most
  static constexpr double kRefill = 0.25;  // sends of credit a period
  double creditAt(SteadyClock::time_point t) const;

  SteadyClock::duration period_;
  SteadyClock::time_point last_, next_;
  double credit_ = kBurst;  // at last_
};

}  // namespace radio
}  // namespace prismbot
