// One raw PWM per motor (0..65535, as the firmware takes them), in the robot
// description's motor order: the value every part passes around as "a
// command". A Prism bot has 2 to 4 motors (the Crazyflie's M1-M4); the thesis
// robot's are motor 0 = left (M4) and motor 1 = right (M1).
#pragma once

#include <algorithm>
#include <array>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace prismbot {

constexpr int kMinMotors = 2;
constexpr int kMaxMotors = 4;

class MotorPwm {
 public:
  // Two motors at zero: the thesis robot stopped.
  MotorPwm() = default;
  // MotorPwm{left, right}, MotorPwm{m0, m1, m2}, ...: 2 to 4 values.
  MotorPwm(std::initializer_list<unsigned> values) : motors_(static_cast<int>(values.size())) {
    checkCount(motors_);
    std::copy(values.begin(), values.end(), value_.begin());
  }
  static MotorPwm zeros(int motors) {
    checkCount(motors);
    MotorPwm p;
    p.motors_ = motors;
    return p;
  }

  int motors() const { return motors_; }
  unsigned operator[](int i) const { return value_[index(i)]; }
  unsigned& operator[](int i) { return value_[index(i)]; }
  const unsigned* begin() const { return value_.data(); }
  const unsigned* end() const { return value_.data() + motors_; }

  // Sum over the motors (the MDP's speed term, the excitation's "how hard").
  double total() const {
    double s = 0.0;
    for (unsigned v : *this) s += v;
    return s;
  }
  bool isZero() const {
    return std::all_of(begin(), end(), [](unsigned v) { return v == 0; });
  }
  // "12000/30000" (one value per motor), for logs and error messages.
  std::string toString() const {
    std::string s;
    for (unsigned v : *this) s += (s.empty() ? "" : "/") + std::to_string(v);
    return s;
  }

  static void checkCount(int motors) {
    if (motors < kMinMotors || motors > kMaxMotors) {
      throw std::invalid_argument("a Prism bot has 2 to 4 motors, not " + std::to_string(motors));
    }
  }

 private:
  std::size_t index(int i) const {
    if (i < 0 || i >= motors_) {
      throw std::out_of_range("motor " + std::to_string(i) + " of a " + std::to_string(motors_) +
                              "-motor command");
    }
    return static_cast<std::size_t>(i);
  }

  std::array<unsigned, kMaxMotors> value_{};  // past motors_: zero
  int motors_ = 2;
};

inline bool operator==(const MotorPwm& a, const MotorPwm& b) {
  return a.motors() == b.motors() && std::equal(a.begin(), a.end(), b.begin());
}
inline bool operator!=(const MotorPwm& a, const MotorPwm& b) { return !(a == b); }

// The command at `index` of the grid with each motor at each of `levels`
// (levels^motors of them), motor 0's level the slowest to change: two motors
// give (l0, l0), (l0, l1), ..., the thesis table's order, index i * n + j for
// left level i, right j.
inline MotorPwm gridCommand(const std::vector<double>& levels, int motors, std::size_t index) {
  MotorPwm pwm = MotorPwm::zeros(motors);
  for (int m = motors - 1; m >= 0; --m, index /= levels.size()) {
    pwm[m] = static_cast<unsigned>(levels[index % levels.size()]);
  }
  return pwm;
}

// Every command of that grid, in index order.
inline std::vector<MotorPwm> levelGrid(const std::vector<double>& levels, int motors) {
  MotorPwm::checkCount(motors);
  std::size_t count = 1;
  for (int m = 0; m < motors; ++m) count *= levels.size();
  std::vector<MotorPwm> grid;
  grid.reserve(count);
  for (std::size_t k = 0; k < count; ++k) grid.push_back(gridCommand(levels, motors, k));
  return grid;
}

}  // namespace prismbot
