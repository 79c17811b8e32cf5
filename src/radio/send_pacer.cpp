#include "prismbot/radio/send_pacer.h"

#include <algorithm>

namespace prismbot {
namespace radio {

SendPacer::SendPacer(double rate_hz, SteadyClock::time_point start)
    : period_(std::chrono::duration_cast<SteadyClock::duration>(
          std::chrono::duration<double>(1.0 / rate_hz))),
      last_(start),
      next_(start) {}

double SendPacer::creditAt(SteadyClock::time_point t) const {
  const double periods =
      std::chrono::duration<double>(t - last_) / std::chrono::duration<double>(period_);
  return std::min(kBurst, credit_ + kRefill * std::max(0.0, periods));
}

SteadyClock::time_point SendPacer::due(bool changed) const {
  if (!changed) return next_;
  // When the credit reaches one send (in the past: at once).
  const double wait = std::max(0.0, 1.0 - credit_) / kRefill;
  return std::min(next_, last_ + std::chrono::duration_cast<SteadyClock::duration>(wait * period_));
}

void SendPacer::sent(SteadyClock::time_point at) {
  const bool on_grid = at >= next_;
  credit_ = std::max(0.0, creditAt(at) - (on_grid ? 0.0 : 1.0));
  last_ = at;
  next_ = on_grid ? next_ + period_ : at + period_;
}

bool SendPacer::late(SteadyClock::time_point now) {
  if (now <= next_) return false;
  next_ = now;
  return true;
}

}  // namespace radio
}  // namespace prismbot
