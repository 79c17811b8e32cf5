// A nodelet's parameters in one table: each name with its default, its type
// and its range. The table is the one source of the defaults: the nodelet reads
// rosparam through it (ros_util::ParamReader), the documented
// config/<nodelet>.yaml is checked against it (test_param_defaults), and the
// launch files pass only what a user overrides. ROS-free.
#pragma once

#include <string>
#include <variant>
#include <vector>

namespace prismbot {

using ParamValue = std::variant<bool, int, double, std::string, std::vector<double>>;

struct ParamSpec {
  std::string name;     // relative to the private namespace, "area/x_min" for a nested one
  ParamValue fallback;  // the default; its alternative is the parameter's type
  double min = 0;       // range of a number, or of each element of a list
  double max = 0;
};

class ParamTable {
 public:
  // open_namespaces: sub-namespaces read by someone else (a strategy's own
  // section), whose keys the table does not list.
  ParamTable(std::string owner, std::vector<ParamSpec> specs,
             std::vector<std::string> open_namespaces = {});

  const std::string& owner() const { return owner_; }
  const std::vector<ParamSpec>& specs() const { return specs_; }
  // Throws std::logic_error: asking for a name the table lacks is a bug.
  const ParamSpec& at(const std::string& name) const;
  template <class T>
  const T& fallback(const std::string& name) const {
    return std::get<T>(at(name).fallback);
  }
  // In the table, or below one of the open namespaces.
  bool known(const std::string& name) const;
  // "unknown parameter 'gian' (did you mean 'gain'?)".
  std::string unknownMessage(const std::string& name) const;

 private:
  std::string owner_;
  std::vector<ParamSpec> specs_;
  std::vector<std::string> open_;
};

// The known name closest to `name` by edit distance ("" if none is close).
std::string nearestName(const std::string& name, const std::vector<std::string>& known);
// A value as YAML would print it: true, 3, 0.2, "text", [1, 2].
std::string toString(const ParamValue& value);

}  // namespace prismbot
