// Checks shared by the parameter validations of the ROS-free cores.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace prismbot {

// A parameter that must be a positive, finite number (s, m, rad, ...):
// throws std::invalid_argument "NAME: must be > 0 and finite, not VALUE".
inline void requirePositive(double value, const std::string& name) {
  if (value > 0 && std::isfinite(value)) return;
  std::ostringstream m;
  m << name << ": must be > 0 and finite, not " << value;
  throw std::invalid_argument(m.str());
}

}  // namespace prismbot
