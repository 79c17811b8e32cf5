#include "prismbot/common/command_line.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "prismbot/common/param_table.h"

namespace prismbot {

CommandLine& CommandLine::option(const std::string& name,
                                 std::function<void(const std::string&)> take) {
  return values(name, 1, [take](const std::vector<std::string>& v) { take(v[0]); });
}

CommandLine& CommandLine::option(const std::string& name, std::string& field) {
  return option(name, [&field](const std::string& v) { field = v; });
}

CommandLine& CommandLine::values(const std::string& name, int count,
                                 std::function<void(const std::vector<std::string>&)> take) {
  options_[name] = {count, std::move(take)};
  return *this;
}

CommandLine& CommandLine::flag(const std::string& name, std::function<void()> take) {
  flags_[name] = std::move(take);
  return *this;
}

CommandLine& CommandLine::positional(std::function<void(const std::string&)> take) {
  positional_ = std::move(take);
  return *this;
}

std::string CommandLine::nearest(const std::string& unknown) const {
  std::vector<std::string> known;
  for (const auto& o : options_) known.push_back(o.first);
  for (const auto& f : flags_) known.push_back(f.first);
  return nearestName(unknown, known);  // the parameters' own rule (param_table.h)
}

bool CommandLine::parse(int argc, char** argv, std::ostream& help_out) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      help_out << usage_;
      return false;
    }
    if (const auto o = options_.find(a); o != options_.end()) {
      const int count = o->second.first;
      if (i + count >= argc) {
        throw std::invalid_argument(
            a + (count == 1 ? " needs a value" : " needs " + std::to_string(count) + " values"));
      }
      o->second.second(std::vector<std::string>(argv + i + 1, argv + i + 1 + count));
      i += count;
    } else if (const auto f = flags_.find(a); f != flags_.end()) {
      f->second();
    } else if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1]))) {
      const std::string near = nearest(a);
      throw std::invalid_argument("unknown option '" + a + "'" +
                                  (near.empty() ? "" : " (did you mean " + near + "?)") +
                                  " (see --help)");
    } else if (positional_) {
      positional_(a);
    } else {
      throw std::invalid_argument("unexpected argument '" + a + "' (see --help)");
    }
  }
  return true;
}

bool CommandLine::parse(int argc, char** argv) { return parse(argc, argv, std::cout); }

long long wholeNumber(const std::string& option, const std::string& text, long long min,
                      long long max) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end || errno == ERANGE || n < min || n > max) {
    throw std::invalid_argument(option + ": '" + text + "' is not a whole number from " +
                                std::to_string(min) + " to " + std::to_string(max));
  }
  return n;
}

double realNumber(const std::string& option, const std::string& text, double min, double max) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end || !std::isfinite(v) || v < min || v > max) {
    std::ostringstream why;
    why << option << ": '" << text << "' is not a number from " << min << " to " << max;
    throw std::invalid_argument(why.str());
  }
  return v;
}

std::vector<double> numberList(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    out.push_back(realNumber(option, item, -HUGE_VAL, HUGE_VAL));
  }
  if (out.empty())
    throw std::invalid_argument(option + ": needs a number or a comma-separated list");
  return out;
}

}  // namespace prismbot
