// Logging injected into the ROS-free cores: a nodelet passes a callback that
// forwards to rosconsole, a test or tool passes its own (or none).
#pragma once

#include <functional>
#include <string>

namespace prismbot {

enum class LogLevel { Debug, Info, Warn, Error };

using Logger = std::function<void(LogLevel, const std::string&)>;

inline void logTo(const Logger& logger, LogLevel level, const std::string& text) {
  if (logger) logger(level, text);
}

}  // namespace prismbot
