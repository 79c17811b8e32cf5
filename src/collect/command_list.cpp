#include "prismbot/collect/command_list.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace prismbot {
namespace collect {

std::vector<MotorPwm> loadCommandList(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file + ": cannot open the command list");
  std::vector<MotorPwm> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::vector<unsigned> values;
    std::string field;
    while (fields >> field) {
      std::size_t used = 0;
      long v = -1;
      try {
        v = std::stol(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != field.size() || v < 0 || v > 65535) {
        throw std::invalid_argument(file + " line " + std::to_string(number) + ": '" + field +
                                    "' is not a PWM (a whole number 0..65535)");
      }
      values.push_back(static_cast<unsigned>(v));
    }
    if (values.empty()) continue;
    const auto where = file + " line " + std::to_string(number) + ": ";
    if (values.size() < static_cast<std::size_t>(kMinMotors) ||
        values.size() > static_cast<std::size_t>(kMaxMotors) ||
        (!out.empty() && static_cast<int>(values.size()) != out.front().motors())) {
      throw std::invalid_argument(
          where + std::to_string(values.size()) + " values; every command needs one PWM per motor" +
          (out.empty() ? std::string(" (2 to 4)")
                       : " (" + std::to_string(out.front().motors()) + ", as the first)"));
    }
    MotorPwm pwm = MotorPwm::zeros(static_cast<int>(values.size()));
    for (std::size_t m = 0; m < values.size(); ++m) pwm[static_cast<int>(m)] = values[m];
    out.push_back(pwm);
  }
  if (out.empty()) throw std::invalid_argument(file + ": no commands");
  return out;
}

}  // namespace collect
}  // namespace prismbot
